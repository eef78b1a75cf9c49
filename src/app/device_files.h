#pragma once
// From generator files to a packaged device's files (docs/device.md): the generator each file asks for,
// and device.json, the dimension tables and a DXF of each generator's plates, written the same way by
// `sixbar device` and `sixbar design`.
#include <string>
#include <vector>

#include "device/packaging.h"
#include "io/generator_file.h"
#include "io/output_folder.h"

namespace sixbar::app {

// The generator a file asks the device to build: the refined one when it has one.
device::GeneratorDesign generator_design(const io::GeneratorFile& generator);

// Stages every file into `out` (published by the caller) and returns their names in the order written.
// `min_transmission` is the packaging check's limit, recorded in device.json.
std::vector<std::string> write_device_files(io::OutputFolder& out, const device::Packaging& packaging,
                                            double min_transmission);

}  // namespace sixbar::app
