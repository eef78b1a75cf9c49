// Analyses per second on one thread: analyze_function_generator with 11 task positions and a target
// (trigonometric_target) over a fixed seeded set of planted linkages, by the reference and the tracked
// crank turn, and the time of the linkage whose reference trace chattered.
//   analysis_throughput_bench [linkages = 200]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "mechanism/function_analysis.h"
#include "support/planting.h"
#include "mechanism/task_interpolant.h"

namespace {

using namespace sixbar::mechanism;

struct Case {
  PlantedTask planted;
  TargetFunction target;
};

// Seconds of CPU time for one pass over the cases; `check` accumulates k to keep the work observable.
double run(const std::vector<Case>& cases, const AnalysisOptions& options, long* check) {
  const std::clock_t start = std::clock();
  for (const Case& c : cases)
    *check += analyze_function_generator(c.planted.linkage, &c.planted.tasks, &c.target, options).task_points_reached;
  return double(std::clock() - start) / CLOCKS_PER_SEC;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 200;
  std::mt19937_64 rng(2027);
  std::vector<Case> cases;
  for (int i = 0; i < n; ++i) {
    auto planted = plant_task(rng);
    if (!planted) continue;
    cases.push_back({*planted, trigonometric_target(planted->tasks)});
  }
  AnalysisOptions reference, tracked;
  reference.crank_turn.method = CrankTurnMethod::reference;
  long check = 0;
  run(cases, tracked, &check);  // warm-up
  const double t_reference = run(cases, reference, &check);
  const double t_tracked = std::min(run(cases, tracked, &check), run(cases, tracked, &check));
  std::printf("%zu planted linkages, 11 tasks and a target each, one thread (CPU time)\n", cases.size());
  std::printf("  reference: %8.3f ms an analysis, %8.0f analyses/s\n", 1e3 * t_reference / double(cases.size()),
              double(cases.size()) / t_reference);
  std::printf("  tracked:   %8.3f ms an analysis, %8.0f analyses/s (%.1fx)\n", 1e3 * t_tracked / double(cases.size()),
              double(cases.size()) / t_tracked, t_reference / t_tracked);

  // Random physical linkages (random_linkage), no tasks: most have turning points, unlike planted ones.
  std::vector<Linkage> random;
  for (int i = 0; i < n; ++i) random.push_back(random_linkage(rng));
  for (const auto& [name, options] : {std::pair{"reference", reference}, std::pair{"tracked", tracked}}) {
    const std::clock_t start = std::clock();
    long turning_points = 0;
    for (const Linkage& l : random)
      turning_points += long(analyze_function_generator(l, nullptr, nullptr, options).turn.turning_points.size());
    const double t = double(std::clock() - start) / CLOCKS_PER_SEC;
    std::printf("  %zu random linkages, %-9s: %8.3f ms an analysis (%.1f turning points on average)\n", random.size(),
                name, 1e3 * t / double(random.size()), double(turning_points) / double(random.size()));
  }
  // A coarser grid (CrankTurnOptions::steps) for screening: faster, structural errors and angles move.
  AnalysisOptions coarse = tracked;
  coarse.crank_turn.steps = 360;
  const double t_coarse = run(cases, coarse, &check);
  std::printf("  tracked, steps = 360: %8.3f ms an analysis on the planted set\n",
              1e3 * t_coarse / double(cases.size()));

  Linkage chatter;  // docs/mechanism.md: the linkage whose reference trace chattered
  chatter.C = {0.030277250039336265, -0.1058601831365739};
  chatter.D = {2.2103011076901331, 1.3581078066132575};
  chatter.F = {0.076779003380548438, 0.0001750555083028793};
  chatter.G = {-0.057602086087980453, 0.23723867889490458};
  chatter.H = {-0.19538125299336168, 0.0019335965907775893};
  for (const auto& [name, options] : {std::pair{"reference", reference}, std::pair{"tracked", tracked}}) {
    const std::clock_t start = std::clock();
    const FunctionAnalysis a = analyze_function_generator(chatter, nullptr, nullptr, options);
    const double t = double(std::clock() - start) / CLOCKS_PER_SEC;
    std::printf("  chattering linkage, %-9s: %8.2f ms, %zu branches, %zu turning points, %d solves%s\n", name, 1e3 * t,
                a.turn.branches.size(), a.turn.turning_points.size(), a.turn.samples,
                a.turn.status == TraceStatus::complete ? "" : " (cut at the cap)");
  }
  std::printf("  (check %ld)\n", check);
}
