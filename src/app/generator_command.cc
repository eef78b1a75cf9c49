// `sixbar generator FUNCTIONS.json --joint J [--sets N] [--budget T] [--seed S] [--tolerance E] [--out DIR]`:
// from one fitted joint function to a chosen Stephenson II generator: task-position sets synthesized from
// the generic set and their candidates analysed, pooled and ranked, until one meets the target.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/command.h"
#include "app/duration.h"
#include "app/flag_checks.h"
#include "app/mpi_context.h"
#include "app/sweep_files.h"
#include "app/synthesis_set.h"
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
  int sets = 6, threads = 0, refine = candidates::kRefineCandidates;
  std::uint64_t seed = 1;
  double tolerance = 0.02;
  bool progress = true;
};

candidates::SearchOptions search_options(const GeneratorFlags& flags) {
  candidates::SearchOptions o;
  o.sets = flags.sets;
  o.budget_seconds = parse_duration_seconds(flags.budget, "--budget");
  o.seed = flags.seed;
  o.tolerance = flags.tolerance;
  o.threads = local_threads(flags.threads);
  o.refine_candidates = flags.refine;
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
                         ": compute it once with `sixbar generic --task-space` "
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
  note_former_base_point(generic, "sixbar generator");
  synthesis::SynthesisOptions synthesis_options;
  synthesis_options.threads = options.threads;
  synthesis_options.progress = flags.progress;
  const candidates::SearchResult r = candidates::search_generator(
      joint, functions[joint], candidates::generic_set_synthesizer(generic, synthesis_options), options);
  write_sweep_files(out, r, options.evaluation.ranking);
  if (r.chosen) {
    io::write_generator_file(out.file("generator.json"), generator_record(*r.chosen));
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
  if (const auto& g = r.chosen->refined)
    std::printf("refined (built): structural error %.4g rad, meets f at %zu points, transmission %.1f..%.1f deg, "
                "link-length ratio %.3g\n", g->after.structural_error, g->meet_phi.size(),
                g->after.transmission.min * 57.29577951308232, g->after.transmission.max * 57.29577951308232,
                g->after.link_length_ratio);
  std::printf("written: %s (generator.json, tasks.json, candidates.csv, sets.csv)\n", flags.out.c_str());
}

const CommandRegistration registration({"generator", 57, [](CLI::App& app) {
  auto flags = std::make_shared<GeneratorFlags>();
  auto* command = app.add_subcommand("generator", "From a joint function to a chosen generator: a sweep of task-position sets");
  command->add_option("FUNCTIONS", flags->functions, "functions.json, as `sixbar fit` writes it")->required();
  command->add_option("--joint", flags->joint, "A, B, C or D")->required();
  command->add_option("--sets", flags->sets, "Task-position sets at most")->capture_default_str();
  command->add_option("--budget", flags->budget, "No new set is started after this (90s, 15m, 1h)")->capture_default_str();
  command->add_option("--seed", flags->seed, "Seed of the sets' phases")->capture_default_str()->check(unsigned_integer());
  command->add_option("--tolerance", flags->tolerance, "Structural error over the turn that meets the target (rad)")
      ->capture_default_str();
  command->add_option("--refine", flags->refine, "Best candidates refined over the turn (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  command->add_option("--generic", flags->generic, "Generic or task-space set (default: the cached one)");
  command->add_option("--threads", flags->threads, "Worker threads (0: all cores)")->check(thread_count());
  command->add_option("--out", flags->out, "Output folder")->capture_default_str()->check(non_empty());
  command->add_flag("!--no-progress", flags->progress, "No progress lines on stderr");
  command->callback([flags] { run_generator(*flags); });
}});

}  // namespace
}  // namespace sixbar::app
