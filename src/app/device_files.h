#pragma once
// The files of a packaged device (docs/device.md): device.json, the dimension tables and a DXF of each
// generator's plates, written the same way by `sixbar device` and `sixbar design`.
#include "device/packaging.h"
#include "io/output_folder.h"

namespace sixbar::app {

// Stages every file into `out` (published by the caller) and returns their names in the order written.
// `min_transmission` is the packaging check's limit, recorded in device.json.
std::vector<std::string> write_device_files(io::OutputFolder& out, const device::Packaging& packaging,
                                            double min_transmission);

}  // namespace sixbar::app
