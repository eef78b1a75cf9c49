#include "synthesis/route_pilot.h"

#include <algorithm>
#include <chrono>

#include "homotopy/parameter_homotopy.h"
#include "synthesis/cognate_choice.h"
#include "synthesis/route.h"
#include "synthesis/tracking_space.h"

namespace sixbar::synthesis {

using mechanism::kNumUnknowns;

namespace {

// The sum of the paths' steps, each at most twice the median: the few paths that crawl near a real task
// (the careful pass's, thousands of steps each) decide a plain sum over a sample of 256 by chance. On
// planted case 17 the plain sum of 256 paths ranked the candidates' costs unlike 4096 other paths did
// (docs/benchmarks.md, "Twelfth session").
std::size_t winsorized_sum(const std::vector<std::size_t>& steps) {
  if (steps.empty()) return 0;
  std::vector<std::size_t> order = steps;
  const auto middle = order.begin() + static_cast<std::ptrdiff_t>(order.size() / 2);
  std::nth_element(order.begin(), middle, order.end());
  const std::size_t cap = 2 * *middle;
  std::size_t sum = 0;
  for (std::size_t s : steps) sum += std::min(s, cap);
  return sum;
}

}  // namespace

std::uint64_t route_candidate_seed(std::uint64_t seed, int k) {
  return k == 0 ? seed : homotopy::path_seed(seed, static_cast<std::size_t>(k));
}

RoutePilot pilot_route(const mechanism::Parameters& task, const GenericSet& set, const SynthesisOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  RoutePilot pilot;
  pilot.seed = options.seed;
  const std::size_t orbits = set.orbits();
  const std::size_t sample = std::min(options.pilot_paths, orbits / std::max<std::size_t>(1, options.pilot_share));
  if (options.route_candidates <= 1 || sample == 0 || sample < std::min<std::size_t>(16, options.pilot_paths))
    return pilot;
  pilot.paths = sample;
  const std::size_t stride = orbits / pilot.paths;

  const TrackingSpace space(set);
  const homotopy::System& system = space.system();
  homotopy::SolveOptions solve;
  solve.threads = options.threads;
  solve.lanes = options.lanes;
  std::vector<Complex> near(kNumUnknowns * pilot.paths);
  std::vector<std::size_t> arrived;
  std::vector<std::size_t> path_steps(pilot.paths);
  for (int k = 0; k < options.route_candidates; ++k) {
    const Route route =
        synthesis_route(set, task, homotopy::gamma_from_seed(route_candidate_seed(options.seed, k)), options.final_stretch);
    std::fill(path_steps.begin(), path_steps.end(), 0);
    arrived.clear();
    const homotopy::ParameterHomotopy first(system, route.first_stretch.from, route.first_stretch.to,
                                            route.first_stretch.gamma);
    solve.tracker = options.tracker;
    solve.lockstep = options.lockstep;
    homotopy::track_paths(
        first, pilot.paths,
        [&](std::size_t i, Complex* x) {
          const Complex* start = set.representatives.data() + kNumUnknowns * stride * i;
          std::copy(start, start + kNumUnknowns, x);
        },
        solve,
        [&](const homotopy::Endpoint& e) {
          path_steps[e.path] += static_cast<std::size_t>(e.result.steps + e.result.rejected_steps);
          if (!homotopy::is_success(e.result.code)) return;
          std::copy(e.result.x.begin(), e.result.x.end(), near.begin() + static_cast<std::ptrdiff_t>(kNumUnknowns * e.path));
          arrived.push_back(e.path);
        });
    // The final stretch as synthesize tracks it: from the best conditioned cognates, then from a
    // task-space set the quick pass, then the careful tracker for the paths the quick pass did not end finite
    // (in lock-step where synthesize tracks so).
    const homotopy::ParameterHomotopy final_stretch(system, route.final_stretch.from, route.final_stretch.to,
                                                    route.final_stretch.gamma);
    if (options.best_conditioned_start) choose_best_conditioned_cognates(final_stretch, 1.0, near, arrived, options.threads);
    auto track_final = [&](const homotopy::TrackerOptions& tracker, bool lockstep, std::vector<std::size_t>& not_finite) {
      std::vector<std::size_t> paths;
      paths.swap(not_finite);
      solve.tracker = tracker;
      solve.lockstep = lockstep;
      homotopy::track_paths(
          final_stretch, paths.size(),
          [&](std::size_t i, Complex* x) {
            const Complex* start = near.data() + kNumUnknowns * paths[i];
            std::copy(start, start + kNumUnknowns, x);
          },
          solve,
          [&](const homotopy::Endpoint& e) {
            path_steps[paths[e.path]] += static_cast<std::size_t>(e.result.steps + e.result.rejected_steps);
            if (e.result.code != homotopy::PathCode::success) not_finite.push_back(paths[e.path]);
          });
    };
    if (set.task_space) {
      track_final(options.task_space_quick_tracker, options.lockstep, arrived);
      track_final(options.task_space_final_tracker, false, arrived);
    } else {
      track_final(options.final_tracker, false, arrived);
    }
    pilot.steps.push_back(winsorized_sum(path_steps));
    if (pilot.steps.back() < pilot.steps[static_cast<std::size_t>(pilot.candidate)]) pilot.candidate = k;
  }
  pilot.seed = route_candidate_seed(options.seed, pilot.candidate);
  pilot.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return pilot;
}

}  // namespace sixbar::synthesis
