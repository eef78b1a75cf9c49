// `sixbar candidates TASKS.json --synthesis SYNTH_DIR [--out DIR]`: every physical linkage of a synthesis
// as a design candidate (redundant pairs removed, missing cognates added), analysed over a full crank
// turn against the target function, ranked, with the paper's Table 4 counts and drawings of the best.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/command.h"
#include "app/flag_checks.h"
#include "app/progress_line.h"
#include "candidates/evaluation.h"
#include "io/candidates_file.h"
#include "io/input_error.h"
#include "io/json_file.h"
#include "io/linkages_csv.h"
#include "io/output_folder.h"
#include "io/synthesis_summary_file.h"
#include "io/task_spec_file.h"
#include "app/candidate_figures.h"

namespace sixbar::app {
namespace {

namespace fs = std::filesystem;

struct CandidatesFlags {
  std::string tasks, synthesis, out = "out/candidates";
  int threads = 0, draw = 3;
  bool progress = true;
};

struct SynthesisFolder {
  std::vector<mechanism::Linkage> linkages;
  double seconds = 0;
};

SynthesisFolder read_synthesis_folder(const fs::path& dir, const candidates::TaskSpec& spec, const std::string& tasks_file) {
  if (!fs::is_directory(dir)) throw io::InputError(dir.string() + ": not a folder (expected the output of `sixbar synthesize`)");
  SynthesisFolder folder;
  for (const auto& j : io::read_linkages_csv(dir / "linkages.csv")) folder.linkages.push_back({j.C, j.D, j.F, j.G, j.H});
  if (fs::exists(dir / "summary.json")) folder.seconds = io::read_synthesis_seconds(dir / "summary.json").value_or(0.0);
  const std::size_t off = candidates::count_off_task(folder.linkages, spec.tasks);
  if (off > folder.linkages.size() / 2)
    throw io::InputError((dir / "linkages.csv").string() + ": " + std::to_string(off) + " of " +
                         std::to_string(folder.linkages.size()) + " linkages do not solve the task positions of " +
                         tasks_file + ": the synthesis was made for other task positions");
  if (off > 0)
    std::fprintf(stderr, "sixbar candidates: warning: %zu linkages of %s do not solve the task positions; kept\n", off,
                 (dir / "linkages.csv").string().c_str());
  return folder;
}

void print_summary(const candidates::Evaluation& e, const candidates::RankingOptions& ranking) {
  const auto& t = e.table4;
  std::printf("%zu linkage solutions -> %zu design candidates (%zu redundant removed, %zu cognates added)\n",
              t.linkage_solutions, t.design_candidates, e.set.redundant_removed, e.set.cognates_added);
  std::printf("k-point mechanisms: 11: %zu, 10: %zu, 9: %zu, 8: %zu, 7: %zu, 6: %zu; fully rotating: %zu\n",
              t.k_points(11), t.k_points(10), t.k_points(9), t.k_points(8), t.k_points(7), t.k_points(6), t.fully_rotating);
  std::printf("analysis %.2f s\n", t.analysis_seconds);
  if (e.ranked.empty()) return;
  const auto& m = e.best_metrics();
  std::printf("best: %s, k = %d, crank %s, structural error %.3g rad over the turn, transmission %.1f..%.1f deg\n",
              candidates::tier_name(candidates::tier_of(m, ranking)), m.k,
              m.crank_fully_rotates ? "turns fully" : "does not turn fully", m.structural_error,
              m.transmission.min * 57.29577951308232, m.transmission.max * 57.29577951308232);
}

void run_candidates(const CandidatesFlags& flags) {
  const candidates::TaskSpec spec = io::load_task_spec_file(flags.tasks);
  const SynthesisFolder folder = read_synthesis_folder(flags.synthesis, spec, flags.tasks);
  io::OutputFolder out(flags.out);

  candidates::EvaluationOptions options;
  options.batch.threads = flags.threads;
  ProgressLine progress("analysing candidates", flags.progress);
  options.batch.progress = [&progress](std::size_t done, std::size_t total) { progress.update(done, total); };
  candidates::Evaluation e = candidates::evaluate_candidates(folder.linkages, spec, options);
  e.table4.synthesis_seconds = folder.seconds;

  io::write_candidates_csv(out.file("candidates.csv"), e.set, e.metrics, e.ranked, options.ranking);
  io::save_table4_file(out.file("table4.json"), e.table4);
  const std::vector<std::string> figures = draw_best_candidates(out, e, spec, flags.draw);
  out.publish();
  print_summary(e, options.ranking);
  std::printf("written: %s/candidates.csv, %s/table4.json and %zu drawings\n", flags.out.c_str(), flags.out.c_str(),
              figures.size());
}

const CommandRegistration registration({"candidates", 55, [](CLI::App& app) {
  auto flags = std::make_shared<CandidatesFlags>();
  auto* command = app.add_subcommand("candidates", "Design candidates of a synthesis, analysed and ranked (Table 4)");
  command->add_option("TASKS", flags->tasks, "TASKS.json with its target, as `sixbar tasks` writes it")->required();
  command->add_option("--synthesis", flags->synthesis, "The folder `sixbar synthesize` wrote for these tasks")->required();
  command->add_option("--out", flags->out, "Output folder")->capture_default_str()->check(non_empty());
  command->add_option("--threads", flags->threads, "Worker threads (0: all cores)")->check(thread_count());
  command->add_option("--draw", flags->draw, "Drawings of this many best candidates")->capture_default_str()->check(CLI::Range(0, 100));
  command->add_flag("!--no-progress", flags->progress, "No progress line on stderr");
  command->callback([flags] { run_candidates(*flags); });
}});

}  // namespace
}  // namespace sixbar::app
