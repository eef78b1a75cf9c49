#include "synthesis/cognate_rescue.h"

#include <algorithm>

#include "mechanism/symmetry.h"

namespace sixbar::synthesis {
namespace {

using mechanism::kNumUnknowns;
using mechanism::kOrbitValues;

using homotopy::Complex;

constexpr int kCognates[] = {1, 2};  // members of mechanism::orbit(): kappa1 x, kappa2 x

}  // namespace

CognateRescue rescue_by_cognates(const homotopy::Homotopy& final_stretch, const std::vector<StoppedPath>& stopped,
                                 const std::function<const Complex*(std::size_t path)>& middle,
                                 homotopy::SolveOptions solve, const homotopy::TrackerOptions& at_task,
                                 const homotopy::TrackerOptions& from_middle) {
  const mechanism::StephensonGroupAction group;
  CognateRescue out;
  out.endpoints.resize(stopped.size());
  for (auto& e : out.endpoints) e.code = homotopy::PathCode::singular;
  std::vector<Complex> orbit(kOrbitValues);
  // Tracks the cognates of stopped[i] for every i in `which`, each from its start_of(i) at t = t_start
  // (t = 1: from the middle point, through the remote side too where there is one), and keeps the best.
  auto try_cognates = [&](const std::vector<std::size_t>& which, auto&& start_of, Complex t_start) {
    std::vector<Complex> x;
    std::vector<std::size_t> of;  // index into stopped
    for (const std::size_t i : which) {
      if (!group.orbit(start_of(i), orbit.data())) continue;
      for (const int k : kCognates) {
        x.insert(x.end(), orbit.begin() + kNumUnknowns * k, orbit.begin() + kNumUnknowns * (k + 1));
        of.push_back(i);
      }
    }
    solve.start_time = nullptr;
    if (t_start != Complex(1)) solve.start_time = [t_start](std::size_t) { return t_start; };
    const homotopy::SolveSummary pass = homotopy::track_paths(
        final_stretch, of.size(),
        [&](std::size_t j, Complex* to) {
          std::copy(x.begin() + static_cast<std::ptrdiff_t>(kNumUnknowns * j),
                    x.begin() + static_cast<std::ptrdiff_t>(kNumUnknowns * (j + 1)), to);
        },
        solve, [&](const homotopy::Endpoint& e) {
          homotopy::PathResult& best = out.endpoints[of[e.path]];
          if (e.result.code != homotopy::PathCode::success) return;
          if (best.code != homotopy::PathCode::success || e.result.condition < best.condition) best = e.result;
        });
    out.seconds += pass.seconds;
    out.steps += pass.steps;
    out.double_double += pass.double_double;
    return of.size();
  };
  std::vector<std::size_t> ended_at_task;
  for (std::size_t i = 0; i < stopped.size(); ++i)
    if (stopped[i].result.t == Complex(0)) ended_at_task.push_back(i);
  solve.tracker = at_task;
  try_cognates(ended_at_task, [&](std::size_t i) { return stopped[i].result.x.data(); }, Complex(0));
  std::vector<std::size_t> rest;
  for (std::size_t i = 0; i < stopped.size(); ++i)
    if (out.endpoints[i].code != homotopy::PathCode::success) rest.push_back(i);
  solve.tracker = from_middle;
  out.tracked = try_cognates(rest, [&](std::size_t i) { return middle(stopped[i].path); }, Complex(1));
  for (const auto& e : out.endpoints) out.rescued += e.code == homotopy::PathCode::success;
  return out;
}

}  // namespace sixbar::synthesis
