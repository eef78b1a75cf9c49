#include "app/design_pipeline.h"

#include <cstdio>
#include <filesystem>
#include <optional>

#include "app/command.h"
#include "app/design_report.h"
#include "app/device_files.h"
#include "app/duration.h"
#include "app/mpi_context.h"
#include "io/stage_ledger.h"
#include "app/sweep_files.h"
#include "app/synthesis_set.h"
#include "candidates/generator_search.h"
#include "device/packaging.h"
#include "device/simulation.h"
#include "io/candidates_file.h"
#include "io/device_figures.h"
#include "io/device_file.h"
#include "io/device_simulation_file.h"
#include "io/functions_file.h"
#include "io/generator_file.h"
#include "io/input_error.h"
#include "io/motion_file.h"
#include "io/output_folder.h"
#include "io/task_spec_file.h"

namespace sixbar::app {

namespace {

namespace fs = std::filesystem;
using trajectory::Joint;

void say(const char* format, auto... args) {
  std::fprintf(stderr, "sixbar design: ");
  std::fprintf(stderr, format, args...);
  std::fprintf(stderr, "\n");
}

struct Run {
  DesignFlags flags;
  candidates::SearchOptions search;  // validated before any work
  fs::path dir, motion_path;
  std::string motion_key;
  trajectory::Motion motion;
  trajectory::JointFunctionFit fit;
  std::optional<synthesis::GenericSet> generic;  // loaded (or computed) when a sweep needs it
  int threads = 0;
};

candidates::SearchOptions search_options(const DesignFlags& flags, int threads) {
  candidates::SearchOptions o;
  o.sets = flags.sets;
  o.budget_seconds = parse_duration_seconds(flags.budget, "--budget");
  o.seed = flags.seed;
  o.tolerance = flags.tolerance;
  o.threads = threads;
  o.refine_candidates = flags.refine;
  if (const std::string why = o.validate(); !why.empty()) throw io::InputError(why);
  if (flags.progress) o.log = [](const std::string& line) { say("%s", line.c_str()); };
  return o;
}

void fit_stage(Run& run) {
  run.motion = io::read_motion_file(run.motion_path);
  run.fit = trajectory::fit_joint_functions(run.motion);
  io::throw_if_failed(run.fit, run.motion, run.motion_path.string());
  io::OutputFolder out(run.dir / "fit");
  io::write_functions_file(out.file("functions.json"), run.fit.functions);
  out.publish();
  say("fit: %s -> %s", run.motion_path.string().c_str(), out.path("functions.json").string().c_str());
}

// One joint's sweep, or its files from an earlier run with the same inputs.
JointDesign generator_stage(Run& run, io::StageLedger& ledger, Joint joint) {
  const std::string name = std::string("generator_") + trajectory::joint_letter(joint);
  const auto& s = run.search;
  const std::string key =
      io::sweep_key(run.motion_key, trajectory::joint_letter(joint), s.sets, s.budget_seconds, s.seed, s.tolerance,
                    candidates::choice_signature(s));
  const fs::path folder = run.dir / name;
  if (ledger.done(name, key)) {
    say("%s: reused from %s", name.c_str(), folder.string().c_str());
    return read_joint_design(folder, joint);
  }
  if (!run.generic) run.generic = provide_synthesis_set(run.threads, run.flags.progress);
  synthesis::SynthesisOptions synthesis_options;
  synthesis_options.threads = run.threads;
  synthesis_options.progress = run.flags.progress;
  say("%s: sweeping task-position sets for f_%c", name.c_str(), trajectory::joint_letter(joint));
  const candidates::SearchResult r = candidates::search_generator(
      joint, run.fit.functions[joint], candidates::generic_set_synthesizer(*run.generic, synthesis_options), s);
  if (!r.chosen)
    throw io::InputError(name + ": no physical linkage in " + std::to_string(r.trials.size()) +
                         " task-position sets: give more --sets or a longer --budget");
  io::OutputFolder out(folder);
  io::write_generator_file(out.file("generator.json"), generator_record(*r.chosen));
  io::save_task_spec_file(out.file("tasks.json"), r.chosen->spec);
  const auto& trial = r.trials[r.pool[r.ranked.front()].trial];
  io::save_table4_file(out.file("table4.json"), trial.table4);
  write_sweep_files(out, r, s.evaluation.ranking);
  out.publish();
  ledger.finish(name, key);
  return read_joint_design(folder, joint);
}

device::Packaging device_stage(Run& run, const std::array<JointDesign, 4>& joints) {
  std::array<device::GeneratorDesign, 4> designs;
  for (Joint j : trajectory::kJoints) {
    designs[static_cast<std::size_t>(j)] = generator_design(joints[static_cast<std::size_t>(j)].generator);
  }
  const device::PackagingOptions options = *device::packaging_preset("default");
  device::Packaging packaging = device::package_device(run.motion, designs, options);
  if (packaging.issue) return packaging;
  io::OutputFolder out(run.dir / "device");
  write_device_files(out, packaging, options.min_transmission);
  out.publish();
  say("device: four generators on one crank, envelope %.4g -> %s", packaging.envelope, out.folder().string().c_str());
  return packaging;
}

device::SimulationResult simulate_stage(Run& run, const device::Device& machine) {
  device::SimulationOptions options;
  options.steps = run.flags.steps;
  const device::SimulationResult result = device::simulate(machine, device::simulation_target(run.motion, run.fit), options);
  io::OutputFolder out(run.dir / "simulation");
  io::write_simulation_csv(out.file("simulation.csv"), result);
  io::write_simulation_errors(out.file("errors.json"), result, options);
  io::wingtip_path_figure(machine, result).save(out.file("wingtip_path.svg"));
  io::device_joint_functions_figure(result).save(out.file("joint_functions.svg"));
  io::generator_poses_figure(machine, result).save(out.file("generators.svg"));
  out.publish();
  say("simulation: %zu rows, %s -> %s", result.rows.size(), result.completed ? "every turn completed" : "the machine stopped",
      out.folder().string().c_str());
  return result;
}

}  // namespace

void run_design(const DesignFlags& flags) {
  Run run;
  run.flags = flags;
  run.threads = local_threads(flags.threads);
  run.search = search_options(flags, run.threads);
  if (flags.steps < 16 || flags.steps > 100000) throw io::InputError("--steps: must lie in [16, 100000]");
  run.motion_path = flags.motion.empty() ? fs::path(data_path("magpie/motion.json")) : fs::path(flags.motion);
  run.motion_key = io::file_fingerprint(run.motion_path);
  run.dir = flags.out;
  { io::OutputFolder check(run.dir); }  // writable, before any long work
  io::StageLedger ledger(run.dir);
  fit_stage(run);
  DesignRecord record;
  record.motion_path = run.motion_path;
  record.motion_fingerprint = run.motion_key;
  record.builtin_magpie = flags.motion.empty();
  record.motion = run.motion;
  record.fit = run.fit;
  for (Joint j : trajectory::kJoints) record.joints[static_cast<std::size_t>(j)] = generator_stage(run, ledger, j);
  const device::Packaging packaging = device_stage(run, record.joints);
  record.packaging = packaging;
  if (packaging.ok()) record.simulation = simulate_stage(run, packaging.device);
  write_design_report(run.dir / "report.html", record);
  say("report: %s", (run.dir / "report.html").string().c_str());
  if (!packaging.ok())
    throw io::InputError((run.dir / (std::string("generator_") + trajectory::joint_letter(packaging.issue->joint)) /
                          "generator.json").string() + ": " + packaging.issue->describe());
  print_design_summary(record);
}

}  // namespace sixbar::app
