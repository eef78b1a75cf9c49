#pragma once
// Fabrication outlines of a generator's links (for DXF): each link a plate around its pivot centres --
// binary links as slots (two lines and two end arcs), ternary links as rounded triangles -- with a hole at
// every pivot, at the sizes of the dimension table, in the layer's plane (motion's units). Geometry only;
// io/dxf_file.h writes it.
#include <string>
#include <vector>

#include "device/dimension_table.h"

namespace sixbar::device {

struct OutlineLine {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
};
struct OutlineArc {
  double cx = 0, cy = 0, radius = 0;
  double start_degrees = 0, end_degrees = 0;  // counter-clockwise from start to end
};
struct OutlineCircle {
  double cx = 0, cy = 0, radius = 0;
};

struct LinkOutline {
  std::string layer;        // "GROUND_AB", "CRANK_AC", "OUTPUT_BDF", "COUPLER_CGH", "DYAD_DG", "DYAD_FH"
  std::string pivots;       // the pivot names it holds, e.g. "BDF"
  std::vector<OutlineLine> lines;
  std::vector<OutlineArc> arcs;
  std::vector<OutlineCircle> holes;  // one per pivot, centred on it
};

struct FabricationOptions {
  double bar_width = 0.16;     // plate width around a pivot, in units of |AB|
  double hole_diameter = 0.05;  // pivot holes, in units of |AB|
};

// The six plates of one generator (the ground link AB as a base plate).
std::vector<LinkOutline> link_outlines(const GeneratorDimensions& generator, const FabricationOptions& options = {});

}  // namespace sixbar::device
