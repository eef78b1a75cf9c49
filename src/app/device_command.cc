// `sixbar device --motion M --generators A.json,B.json,C.json,D.json [--envelope X] [--out DIR]`: the four
// chosen generators packaged on one crank (paper §9, Fig. 8), with dimension tables and DXF outlines.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/device_files.h"
#include "app/flag_checks.h"
#include "device/packaging.h"
#include "io/device_file.h"
#include "io/output_folder.h"
#include "io/generator_file.h"
#include "io/input_error.h"
#include "io/motion_file.h"

namespace sixbar::app {
namespace {

namespace fs = std::filesystem;
using trajectory::Joint;

struct DeviceOptions {
  std::string motion, generators, out = "out/device", preset = "default";
  double envelope = 0, min_transmission_degrees = -1;
};

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  std::string item;
  while (std::getline(s, item, ',')) out.push_back(item);
  return out;
}

// The four generator files, each checked against the motion, ordered by the joint they drive.
std::array<device::GeneratorDesign, 4> read_designs(const std::vector<std::string>& files,
                                                    const trajectory::JointFunctions& functions,
                                                    std::array<std::string, 4>* file_of) {
  if (files.size() != 4)
    throw io::InputError("--generators: expected 4 files (one per joint A, B, C, D), found " + std::to_string(files.size()));
  std::array<device::GeneratorDesign, 4> designs;
  for (const std::string& file : files) {
    const io::GeneratorFile g = io::read_generator_file(file);
    const auto i = static_cast<std::size_t>(g.joint);
    const char letter = trajectory::joint_letter(g.joint);
    if (!(*file_of)[i].empty())
      throw io::InputError(file + ": joint: " + letter + " is already driven by " + (*file_of)[i]);
    (*file_of)[i] = file;
    designs[i] = generator_design(g);
    const double distance = io::function_distance(g.target, functions[g.joint]);
    if (!(distance <= io::kTargetTolerance))
      throw io::InputError(file + ": target: differs from the motion's f_" + std::string(1, letter) + " by up to " +
                           std::to_string(distance) + " rad: the generator was chosen for another motion");
  }
  return designs;
}

void run_device(const DeviceOptions& o) {
  auto options = device::packaging_preset(o.preset);
  if (!options) throw io::InputError("--preset: expected default or strict, found '" + o.preset + "'");
  if (!std::isfinite(o.envelope) || o.envelope < 0) throw io::InputError("--envelope: must be a finite length > 0 (or 0 for the default, l1)");
  options->envelope = o.envelope;
  if (o.min_transmission_degrees >= 0) {
    if (!(o.min_transmission_degrees < 90)) throw io::InputError("--min-transmission: must be in [0, 90) degrees");
    options->min_transmission = o.min_transmission_degrees * std::numbers::pi / 180;
  }
  io::OutputFolder out(o.out);  // writable, before any long work; published only when every file is written
  const fs::path motion_path = o.motion.empty() ? fs::path(data_path("magpie/motion.json")) : fs::path(o.motion);
  const trajectory::Motion motion = io::read_motion_file(motion_path);
  const trajectory::JointFunctionFit fit = trajectory::fit_joint_functions(motion);
  io::throw_if_failed(fit, motion, motion_path.string());
  std::array<std::string, 4> file_of;
  const auto designs = read_designs(split_list(o.generators), fit.functions, &file_of);

  const device::Packaging packaging = device::package_device(motion, designs, *options);
  if (packaging.issue)
    throw io::InputError(file_of[static_cast<std::size_t>(packaging.issue->joint)] + ": " + packaging.issue->describe());
  if (const auto issue = device::validate(packaging.device)) {
    // "generators.X...." names the generator, hence its file; anything else is the motion's.
    const bool generator = issue->item.rfind("generators.", 0) == 0 && issue->item.size() > 11;
    const std::string origin = generator ? file_of[std::size_t(issue->item[11] - 'A')] : motion_path.string();
    throw io::InputError(origin + ": " + issue->item + ": " + issue->what);
  }
  const std::vector<std::string> names = write_device_files(out, packaging, options->min_transmission);
  out.publish();

  std::printf("sixbar device: %s, envelope %.4g, minimum transmission angle %.1f deg\n", motion_path.string().c_str(),
              packaging.envelope, options->min_transmission * 180 / std::numbers::pi);
  for (Joint j : trajectory::kJoints) {
    const auto i = static_cast<std::size_t>(j);
    const device::GeneratorUnit& u = packaging.device[j];
    const device::GeneratorCheck& c = packaging.checks[i];
    std::printf("  %c: %s, |AB| = %.4g, layer %d, %s transmission, transmission angle %.1f..%.1f deg\n",
                trajectory::joint_letter(j), file_of[i].c_str(), u.scale, u.placement.layer,
                device::transmission_name(u.transmission.kind), c.transmission_min * 180 / std::numbers::pi,
                c.transmission_max * 180 / std::numbers::pi);
  }
  for (std::size_t k = 0; k < names.size(); ++k)
    std::printf("  %s %s\n", k == 0 ? "wrote" : "     ", out.path(names[k]).string().c_str());
}

const CommandRegistration registration({"device", 60, [](CLI::App& app) {
  auto* command = app.add_subcommand("device", "Package four chosen generators on one crank (paper §9): device.json, "
                                               "dimension tables, DXF outlines");
  auto o = std::make_shared<DeviceOptions>();
  command->add_option("--motion", o->motion, "motion file (docs/motion-file.md); default: the built-in magpie")->check(non_empty());
  command->add_option("--generators", o->generators, "A.json,B.json,C.json,D.json: one generator file per joint "
                                                     "(docs/generator-file.md), any order")->required();
  command->add_option("--envelope", o->envelope, "side of the square each generator sweeps within (motion's units); "
                                                 "default: l1");
  command->add_option("--min-transmission", o->min_transmission_degrees,
                      "smallest allowed transmission angle, degrees (default 20; strict preset 30)");
  command->add_option("--preset", o->preset, "packaging checks: default or strict")->capture_default_str();
  command->add_option("--out", o->out, "output folder")->capture_default_str()->check(non_empty());
  command->callback([o] { run_device(*o); });
}});

}  // namespace
}  // namespace sixbar::app
