// `sixbar generator FUNCTIONS.json --joint J [--sets N] [--budget T] [--seed S] [--tolerance E] [--out DIR]`:
// from one fitted joint function to a chosen Stephenson II generator: task-position sets synthesized from
// the generic set and their candidates analysed, pooled and ranked, until one meets the target.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/command.h"
#include "app/duration.h"
#include "app/mpi_context.h"
#include "candidates/generator_search.h"
#include "io/candidates_file.h"
#include "io/functions_file.h"
#include "io/generator_file.h"
#include "io/input_error.h"
#include "io/output_folder.h"
#include "io/task_spec_file.h"

namespace sixbar::app {
namespace {

namespace fs = std::filesystem;

struct GeneratorFlags {
  std::string functions, joint, generic, out = "out/generator", budget = "15m";
  int sets = 6, threads = 0;
  std::uint64_t seed = 1;
  double tolerance = 0.02;
  bool progress = true;
};

io::GeneratorFile generator_file(const candidates::ChosenGenerator& g) {
  io::GeneratorFile f;
  f.joint = g.joint;
  f.linkage = {g.linkage.C, g.linkage.D, g.linkage.F, g.linkage.G, g.linkage.H};
  f.phi_start = g.spec.phi_start;
  f.psi_start = g.spec.psi_start;
  f.target = g.spec.target;
  f.tasks.phi.assign(g.spec.tasks.phi.begin(), g.spec.tasks.phi.end());
  f.tasks.psi.assign(g.spec.tasks.psi.begin(), g.spec.tasks.psi.end());
  const auto& m = g.metrics;
  f.crank_fully_rotates = m.crank_fully_rotates;
  f.k = m.k;
  f.defects = {m.defects.circuit, m.defects.branch, m.defects.order, m.defects.unreached};
  f.structural_error = m.structural_error;
  f.structural_error_at_tasks = m.structural_error_at_tasks;
  f.transmission_min = m.transmission.min;
  f.transmission_max = m.transmission.max;
  f.link_length_ratio = m.link_length_ratio;
  return f;
}

void write_sets_csv(const fs::path& path, const candidates::SearchResult& r) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw io::InputError(path.string() + ": cannot write file");
  std::fprintf(f, "set,spacing,phi_start,linkage_solutions,design_candidates,points_11,points_10,points_9,points_8,"
                  "points_7,points_6,fully_rotating,synthesis_seconds,analysis_seconds,best_k,best_structural_error\n");
  for (std::size_t i = 0; i < r.trials.size(); ++i) {
    const auto& t = r.trials[i];
    const auto& c = t.table4;
    const bool has = t.best.has_value();
    std::fprintf(f, "%zu,%s,%.17g,%zu,%zu,%zu,%zu,%zu,%zu,%zu,%zu,%zu,%.3f,%.3f,%d,%.9g\n", i + 1,
                 candidates::spacing_name(t.selection.spacing), t.selection.phi_start, c.linkage_solutions,
                 c.design_candidates, c.k_points(11), c.k_points(10), c.k_points(9), c.k_points(8), c.k_points(7),
                 c.k_points(6), c.fully_rotating, c.synthesis_seconds, c.analysis_seconds,
                 has ? r.pool[*t.best].metrics.k : 0, has ? r.pool[*t.best].metrics.structural_error : 0.0);
  }
  if (std::fclose(f) != 0) throw io::InputError(path.string() + ": write failed");
}

void write_pool_csv(const fs::path& path, const candidates::SearchResult& r, const candidates::RankingOptions& ranking) {
  candidates::CandidateSet set;
  std::vector<candidates::CandidateMetrics> metrics;
  for (const auto& p : r.pool) {
    set.candidates.push_back(p.candidate);
    metrics.push_back(p.metrics);
  }
  io::write_candidates_csv(path, set, metrics, r.ranked, ranking);
}

candidates::SearchOptions search_options(const GeneratorFlags& flags) {
  candidates::SearchOptions o;
  o.sets = flags.sets;
  o.budget_seconds = parse_duration_seconds(flags.budget, "--budget");
  o.seed = flags.seed;
  o.tolerance = flags.tolerance;
  o.threads = local_threads(flags.threads);
  if (const std::string why = o.validate(); !why.empty()) throw io::InputError(why);
  if (flags.progress) o.log = [](const std::string& line) { std::fprintf(stderr, "sixbar generator: %s\n", line.c_str()); };
  return o;
}

fs::path generic_path(const std::string& flag) {
  fs::path path = flag;
  if (path.empty())
    path = fs::exists(synthesis::default_task_space_set_path()) ? synthesis::default_task_space_set_path()
                                                              : synthesis::default_generic_set_path();
  if (!fs::exists(path))
    throw io::InputError("no generic solution set at " + path.string() +
                         ": compute it once with `sixbar generic`, then `sixbar generic --task-space --close` "
                         "(docs/generic-set.md), or pass --generic FILE");
  return path;
}

void run_generator(const GeneratorFlags& flags) {
  const trajectory::Joint joint = io::parse_joint(flags.joint, "--joint");
  candidates::SearchOptions options = search_options(flags);
  const trajectory::JointFunctions functions = io::read_functions_file(flags.functions);
  const fs::path set_path = generic_path(flags.generic);
  io::OutputFolder out(flags.out);
  const synthesis::GenericSet generic = synthesis::load_generic_set(set_path);
  synthesis::SynthesisOptions synthesis_options;
  synthesis_options.threads = options.threads;
  synthesis_options.progress = flags.progress;
  const candidates::SearchResult r = candidates::search_generator(
      joint, functions[joint], candidates::generic_set_synthesizer(generic, synthesis_options), options);
  write_pool_csv(out.file("candidates.csv"), r, options.evaluation.ranking);
  write_sets_csv(out.file("sets.csv"), r);
  if (r.chosen) {
    io::write_generator_file(out.file("generator.json"), generator_file(*r.chosen));
    io::save_task_spec_file(out.file("tasks.json"), r.chosen->spec);
  }
  out.publish();
  if (!r.chosen) {
    std::printf("no physical linkage in %zu task-position sets (%.1f s); nothing chosen\n", r.trials.size(), r.seconds);
    return;
  }
  const auto& m = r.chosen->metrics;
  std::printf("joint %c: %s after %zu sets (%.1f s): k = %d, crank %s, structural error %.4g rad, transmission "
              "%.1f..%.1f deg\n", trajectory::joint_letter(joint), r.chosen->meets_target ? "target met" : "best found",
              r.trials.size(), r.seconds, m.k, m.crank_fully_rotates ? "turns fully" : "does not turn fully",
              m.structural_error, m.transmission.min * 57.29577951308232, m.transmission.max * 57.29577951308232);
  std::printf("written: %s (generator.json, tasks.json, candidates.csv, sets.csv)\n", flags.out.c_str());
}

const CommandRegistration registration({"generator", 57, [](CLI::App& app) {
  auto flags = std::make_shared<GeneratorFlags>();
  auto* command = app.add_subcommand("generator", "From a joint function to a chosen generator: a sweep of task-position sets");
  command->add_option("FUNCTIONS", flags->functions, "functions.json, as `sixbar fit` writes it")->required();
  command->add_option("--joint", flags->joint, "A, B, C or D")->required();
  command->add_option("--sets", flags->sets, "Task-position sets at most")->capture_default_str();
  command->add_option("--budget", flags->budget, "No new set is started after this (90s, 15m, 1h)")->capture_default_str();
  command->add_option("--seed", flags->seed, "Seed of the sets' phases")->capture_default_str();
  command->add_option("--tolerance", flags->tolerance, "Structural error over the turn that meets the target (rad)")
      ->capture_default_str();
  command->add_option("--generic", flags->generic, "Generic or task-space set (default: the cached one)");
  command->add_option("--threads", flags->threads, "Worker threads (0: all cores)");
  command->add_option("--out", flags->out, "Output folder")->capture_default_str();
  command->add_flag("!--no-progress", flags->progress, "No progress lines on stderr");
  command->callback([flags] { run_generator(*flags); });
}});

}  // namespace
}  // namespace sixbar::app
