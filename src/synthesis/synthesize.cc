#include "synthesis/synthesize.h"

#include <algorithm>

#include "homotopy/solution_store.h"
#include "synthesis/stephenson_group.h"

namespace sixbar::synthesis {

SynthesisResult synthesize(const mechanism::Parameters& task, const GenericSet& generic, const SynthesisOptions& options) {
  mechanism::SynthesisSystem system;
  StephensonGroup group;
  std::vector<std::vector<Complex>> starts(generic.orbits());
  for (std::size_t i = 0; i < generic.orbits(); ++i)
    starts[i].assign(generic.representatives.begin() + static_cast<std::ptrdiff_t>(10 * i),
                     generic.representatives.begin() + static_cast<std::ptrdiff_t>(10 * i + 10));
  std::vector<Complex> target(task.begin(), task.end());

  homotopy::SolveOptions solve;
  solve.threads = options.threads;
  solve.seed = options.seed;
  solve.progress = options.progress;
  solve.tracker = options.tracker;

  SynthesisResult result;
  homotopy::SolutionStore finite(10, options.duplicate_tolerance), physical(10, options.duplicate_tolerance);
  std::vector<Complex> orbit(60);
  homotopy::SolveSummary s = homotopy::solve_parameter_homotopy(
      system, generic.parameters, target, starts, solve, [&](const homotopy::Endpoint& e) {
        if (e.result.code != homotopy::PathCode::success) return;
        int members = group.orbit(e.result.x.data(), orbit.data()) ? 6 : 1;
        for (int k = 0; k < members; ++k) {
          const Complex* x = orbit.data() + 10 * k;
          if (!finite.insert(x).second) continue;
          mechanism::Unknowns u;
          std::copy(x, x + 10, u.begin());
          if (!mechanism::is_physical(u, options.physical_tolerance)) continue;
          if (!physical.insert(x).second) continue;
          result.linkages.push_back({mechanism::linkage_from_unknowns(u), e.path, k,
                                     mechanism::relative_residual(u, task), e.result.condition});
        }
      });
  result.summary.paths = s.paths;
  result.summary.finite_nonsingular = finite.size();
  result.summary.physical = result.linkages.size();
  result.summary.at_infinity = s.at_infinity;
  result.summary.singular = s.singular;
  result.summary.failed = s.failed;
  result.summary.double_double = s.double_double;
  result.summary.seconds = s.seconds;
  return result;
}

}  // namespace sixbar::synthesis
