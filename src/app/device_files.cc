#include "app/device_files.h"

#include <string>
#include <vector>

#include "device/dimension_table.h"
#include "device/fabrication_outline.h"
#include "io/device_dimensions_file.h"
#include "io/device_file.h"
#include "io/dxf_file.h"

namespace sixbar::app {

device::GeneratorDesign generator_design(const io::GeneratorFile& g) {
  const io::LinkageJoints& l = g.built_linkage();
  return {g.joint, {l.C, l.D, l.F, l.G, l.H}, g.built_phi_start(), g.built_psi_start(), g.target};
}

std::vector<std::string> write_device_files(io::OutputFolder& out, const device::Packaging& packaging,
                                            double min_transmission) {
  std::vector<std::string> names;
  auto stage = [&](const std::string& name) {
    names.push_back(name);
    return out.file(name);
  };
  const device::DimensionTable table = device::dimension_table(packaging.device, packaging.checks);
  io::write_device_file(stage("device.json"), packaging.device, {packaging.envelope, min_transmission});
  io::write_dimensions_json(stage("dimensions.json"), table);
  io::write_links_csv(stage("links.csv"), table);
  io::write_pivots_csv(stage("pivots.csv"), table);
  for (const device::GeneratorDimensions& g : table.generators)
    io::write_dxf_file(stage(std::string("generator_") + trajectory::joint_letter(g.joint) + ".dxf"),
                       io::outline_drawing(device::link_outlines(g)));
  return names;
}

}  // namespace sixbar::app
