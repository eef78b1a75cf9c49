// `sixbar simulate device.json [--steps N] [--turns K] [--out DIR]`: the device's crank turned K times; every
// generator followed along its assembly branch, the chain's forward kinematics, and the errors against the
// target motion (paper §9, Fig. 9), with figures.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/flag_checks.h"
#include "device/simulation.h"
#include "io/device_figures.h"
#include "io/device_file.h"
#include "io/output_folder.h"
#include "io/device_simulation_file.h"
#include "io/input_error.h"
#include "io/motion_file.h"
#include "trajectory/joint_function_fit.h"

namespace sixbar::app {
namespace {

namespace fs = std::filesystem;
using trajectory::Joint;

struct SimulateOptions {
  std::string device, out = "out/simulate";
  int steps = 720, turns = 1;
};

void print_summary(const device::SimulationResult& r) {
  for (Joint j : trajectory::kJoints) {
    const device::ErrorStats& e = r.joint_errors[static_cast<std::size_t>(j)];
    std::printf("  psi_%c - f_%c: max %.3g rad, RMS %.3g rad\n", trajectory::joint_letter(j),
                trajectory::joint_letter(j), e.max, e.rms);
  }
  std::printf("  wrist to the target path: max %.4g, RMS %.4g\n", r.wrist.max, r.wrist.rms);
  for (const auto* points : {&r.wrist_points, &r.wingtip_points}) {
    std::printf("  %s:", points == &r.wrist_points ? "wrist to W_i  " : "wingtip to V_i");
    for (const auto& p : *points) std::printf(" %.3f", p.distance);
    std::printf("\n");
  }
}

void run_simulate(const SimulateOptions& o) {
  device::SimulationOptions options;
  options.steps = o.steps;
  options.turns = o.turns;
  const std::string issue = device::simulation_options_issue(options);
  if (!issue.empty()) throw io::InputError("--steps/--turns: " + issue);
  io::OutputFolder out(o.out);  // writable, before any long work; published only when every file is written
  std::vector<std::string> names;
  auto stage = [&](const std::string& name) {
    names.push_back(name);
    return out.file(name);
  };
  const io::DeviceFile file = io::read_device_file(o.device);
  const trajectory::JointFunctionFit fit = trajectory::fit_joint_functions(file.device.motion);
  io::throw_if_failed(fit, file.device.motion, o.device + ": motion");
  io::check_targets(file.device, fit.functions, o.device);
  const device::SimulationTarget target = device::simulation_target(file.device.motion, fit);
  const device::SimulationResult result = device::simulate(file.device, target, options);

  io::write_simulation_csv(stage("simulation.csv"), result);
  io::write_simulation_errors(stage("errors.json"), result, options);
  io::wingtip_path_figure(file.device, result).save(stage("wingtip_path.svg"));
  io::device_joint_functions_figure(result).save(stage("joint_functions.svg"));
  io::generator_poses_figure(file.device, result).save(stage("generators.svg"));
  out.publish();

  std::printf("sixbar simulate: %s, %d steps a turn, %d turn(s), %zu rows\n", o.device.c_str(), options.steps,
              options.turns, result.rows.size());
  print_summary(result);
  for (std::size_t k = 0; k < names.size(); ++k)
    std::printf("  %s %s\n", k == 0 ? "wrote" : "     ", out.path(names[k]).string().c_str());
  // A machine that stops is the device file's fault: its results up to the stop are written, then it fails.
  if (!result.completed) {
    const device::SimulationEvent& e = result.events.front();
    char text[200];
    std::snprintf(text, sizeof text, ": generators.%c: %s at crank angle theta = %.6f rad (phi = %.6f): the crank "
                  "cannot turn on", trajectory::joint_letter(e.joint), device::follow_event_name(e.kind), e.theta, e.phi);
    throw io::InputError(o.device + text);
  }
}

const CommandRegistration registration({"simulate", 61, [](CLI::App& app) {
  auto* command = app.add_subcommand("simulate", "Turn a device's crank and compare the wing with the target motion "
                                                 "(paper §9, Fig. 9)");
  auto o = std::make_shared<SimulateOptions>();
  command->add_option("device", o->device, "device.json (sixbar device)")->required();
  command->add_option("--steps", o->steps, "crank steps a turn")->capture_default_str();
  command->add_option("--turns", o->turns, "crank turns")->capture_default_str();
  command->add_option("--out", o->out, "output folder")->capture_default_str()->check(non_empty());
  command->callback([o] { run_simulate(*o); });
}});

}  // namespace
}  // namespace sixbar::app
