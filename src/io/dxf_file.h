#pragma once
// DXF drawings for fabrication (written with dxflib): lines, arcs and circles on named layers, in the
// drawing's units (the motion's: inches for the magpie). Primitives in, file out: the geometry is the
// caller's (device/fabrication_outline.h).
#include <filesystem>
#include <string>
#include <vector>

namespace sixbar::io {

struct DxfLine {
  std::string layer;
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
};
struct DxfArc {
  std::string layer;
  double cx = 0, cy = 0, radius = 0, start_degrees = 0, end_degrees = 0;  // counter-clockwise
};
struct DxfCircle {
  std::string layer;
  double cx = 0, cy = 0, radius = 0;
};

struct DxfDrawing {
  std::vector<std::string> layers;  // every layer the entities use, in the order of the layer table
  std::vector<DxfLine> lines;
  std::vector<DxfArc> arcs;
  std::vector<DxfCircle> circles;
};

// Writes an AutoCAD R12 (AC1009) file, readable by every CAD program. Throws InputError when the file
// cannot be written or an entity names a layer not in `layers`.
void write_dxf_file(const std::filesystem::path& path, const DxfDrawing& drawing);

}  // namespace sixbar::io
