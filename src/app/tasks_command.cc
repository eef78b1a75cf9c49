// `sixbar tasks FUNCTIONS.json --joint J [--start PHI0] [--spacing equal|arclength] [--phi p1,...,p10]
// --out TASKS.json`: 11 task positions on one fitted joint function, with the function as their target.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/command.h"
#include "app/flag_checks.h"
#include "candidates/task_selection.h"
#include "io/functions_file.h"
#include "io/input_error.h"
#include "io/output_folder.h"
#include "io/task_spec_file.h"

namespace sixbar::app {
namespace {

struct TasksFlags {
  std::string functions, joint, spacing = "equal", out = "out/tasks.json";
  double start = 0;
  std::vector<double> phi;
};

candidates::TaskSelection selection_from(const TasksFlags& flags) {
  candidates::TaskSelection s;
  s.phi_start = flags.start;
  if (!flags.phi.empty()) {
    s.spacing = candidates::Spacing::explicit_list;
    // Ten angles after the first, which is 0; or all eleven.
    if (flags.phi.size() == 10) s.phi.push_back(0.0);
    s.phi.insert(s.phi.end(), flags.phi.begin(), flags.phi.end());
  } else {
    try {
      s.spacing = candidates::parse_spacing(flags.spacing);
    } catch (const std::invalid_argument& e) {
      throw io::InputError(std::string("--spacing: ") + e.what());
    }
  }
  if (const std::string why = s.validate(); !why.empty())
    throw io::InputError(std::string(flags.phi.empty() ? "--start" : "--phi") + ": " + why);
  return s;
}

void run_tasks(const TasksFlags& flags) {
  const trajectory::Joint joint = io::parse_joint(flags.joint, "--joint");
  const candidates::TaskSelection selection = selection_from(flags);
  const trajectory::JointFunctions functions = io::read_functions_file(flags.functions);
  io::check_output_file(flags.out);
  const candidates::TaskSpec spec = candidates::choose_task_positions(joint, functions[joint], selection);
  io::save_task_spec_file(flags.out, spec);
  std::printf("joint %c, %s spacing from phi_start %.6f (psi_start %.6f):\n", trajectory::joint_letter(joint),
              candidates::spacing_name(selection.spacing), spec.phi_start, spec.psi_start);
  for (int j = 0; j < mechanism::kTaskPositions; ++j)
    std::printf("  %2d  phi %9.6f  psi %10.6f\n", j, spec.tasks.phi[j], spec.tasks.psi[j]);
  std::printf("written: %s\n", flags.out.c_str());
}

const CommandRegistration registration({"tasks", 45, [](CLI::App& app) {
  auto flags = std::make_shared<TasksFlags>();
  auto* command = app.add_subcommand("tasks", "11 task positions on one joint function, with the function as target");
  command->add_option("FUNCTIONS", flags->functions, "functions.json, as `sixbar fit` writes it")->required();
  command->add_option("--joint", flags->joint, "A, B, C or D")->required();
  command->add_option("--start", flags->start, "phi_start: the function's crank angle at task position 0 (radians)")
      ->capture_default_str();
  command->add_option("--spacing", flags->spacing, "equal (2 pi j / 11) or arclength (equal steps along the curve)")
      ->capture_default_str();
  command->add_option("--phi", flags->phi, "The crank angles of positions 1..10 from phi_start, increasing, below 2 pi")
      ->delimiter(',')
      ->excludes("--spacing");
  command->add_option("--out", flags->out, "The tasks file to write")->capture_default_str()->check(non_empty());
  command->callback([flags] { run_tasks(*flags); });
}});

}  // namespace
}  // namespace sixbar::app
