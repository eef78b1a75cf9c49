#pragma once
// Drawings of a Stephenson II function generator: the linkage in one configuration in the style of the
// paper's Fig. 7 (ground pivots hatched, ternary links shaded, the input crank marked), and its
// input-output curve psi(phi) with every branch and the task points. Geometry in, SVG out: no numerics.
#include <string>
#include <vector>

#include "io/svg.h"

namespace sixbar::io {

// Joint positions in one configuration, in world coordinates (A and B are the ground pivots).
struct LinkageSketch {
  Point2 A, B, C, D, F, G, H;
  std::string title;
};

// Draws the linkage scaled to fit the rectangle, with equal axes (y up).
void draw_linkage(SvgDocument& doc, const LinkageSketch& sketch, double left, double top, double width,
                  double height);
SvgDocument linkage_svg(const LinkageSketch& sketch, double width = 640, double height = 520);

struct InputOutputCurves {
  // Each branch as (phi, psi) samples in radians; drawn in degrees with phi wrapped to [0, 360), the
  // polyline broken where it wraps.
  std::vector<std::vector<Point2>> branches;
  std::vector<Point2> task_points;  // (phi_j, psi_j), radians
  std::vector<Point2> target;       // the target function (phi, psi) over the turn, drawn gray; may be empty
  std::string title;
};

SvgDocument input_output_svg(const InputOutputCurves& curves, double width = 720, double height = 480);

}  // namespace sixbar::io
