#pragma once
// The dimension tables of a device (device/dimension_table.h) as files: `dimensions.json` (everything),
// `links.csv` (joint,link,length) and `pivots.csv` (joint,pivot,x,y), in the motion's units; and the DXF
// drawing of one generator's link outlines (device/fabrication_outline.h). docs/device.md.
#include <filesystem>
#include <vector>

#include "device/dimension_table.h"
#include "device/fabrication_outline.h"
#include "io/dxf_file.h"
#include "io/json_file.h"

namespace sixbar::io {

Json dimension_table_to_json(const device::DimensionTable& table);
void write_dimensions_json(const std::filesystem::path& path, const device::DimensionTable& table);
void write_links_csv(const std::filesystem::path& path, const device::DimensionTable& table);
void write_pivots_csv(const std::filesystem::path& path, const device::DimensionTable& table);

// One DXF layer per link, holding its outline (lines and arcs) and its pivot holes (circles).
DxfDrawing outline_drawing(const std::vector<device::LinkOutline>& outlines);

}  // namespace sixbar::io
