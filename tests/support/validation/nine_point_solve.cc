#include "support/validation/nine_point_solve.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "homotopy/solution_store.h"
#include "support/validation/fourbar_cognates.h"

namespace sixbar::validation {

namespace {

const homotopy::GroupAction& group_of(NinePointForm form) {
  static const CognateGroupAction cognates;
  static const DyadSwapAction swap;
  return form == NinePointForm::eliminated ? static_cast<const homotopy::GroupAction&>(cognates) : swap;
}

// Two Newton steps on the standard form; returns the size of the whole correction relative to
// max(1, |x|_inf), infinity when the Jacobian is singular.
double newton_refine(Complex* x, const Complex* p) {
  constexpr int n = kNinePointUnknowns;
  static const NinePointSystem system;
  Eigen::Matrix<Complex, n, 1> f, step, start = Eigen::Map<Eigen::Matrix<Complex, n, 1>>(x);
  Eigen::Matrix<Complex, n, n> jx;
  for (int it = 0; it < 2; ++it) {
    system.evaluate(x, p, f.data(), jx.data(), nullptr);
    step = Eigen::PartialPivLU<Eigen::Matrix<Complex, n, n>>(jx).solve(f);
    if (!step.allFinite()) return std::numeric_limits<double>::infinity();
    for (int k = 0; k < n; ++k) x[k] -= step[k];
  }
  double scale = 1, moved = 0;
  for (int k = 0; k < n; ++k) {
    scale = std::max(scale, std::abs(x[k]));
    moved = std::max(moved, std::abs(x[k] - start[k]));
  }
  return moved / scale;
}

}  // namespace

NinePointVerification verify_nine_point_set(NinePointForm form, const std::vector<Complex>& representatives,
                                            const std::vector<Complex>& parameters, double residual_tolerance,
                                            double max_correction, double duplicate_tolerance) {
  constexpr int n = kNinePointUnknowns;
  const homotopy::GroupAction& group = group_of(form);
  const int m = group.num_variables(), order = group.order();
  const std::size_t count = representatives.size() / static_cast<std::size_t>(m);
  const Complex* p = parameters.data();

  NinePointVerification v;
  homotopy::SolutionStore store(n, duplicate_tolerance);
  store.reserve(count * static_cast<std::size_t>(order));
  std::vector<Complex> members(static_cast<std::size_t>(order * m));
  Complex lifted[n];
  for (std::size_t r = 0; r < count; ++r) {
    if (!group.orbit(representatives.data() + r * static_cast<std::size_t>(m), members.data())) {
      ++v.undefined;
      continue;
    }
    for (int k = 0; k < order; ++k) {
      const Complex* member = members.data() + k * m;
      if (m == n) {
        std::copy(member, member + n, lifted);
      } else if (!lift_rotations(member, p, lifted)) {
        ++v.undefined;
        continue;
      }
      v.max_residual = std::max(v.max_residual, relative_residual(lifted, p));
      const double correction = newton_refine(lifted, p);
      const double refined = relative_residual(lifted, p);
      v.max_correction = std::max(v.max_correction, correction);
      v.max_refined_residual = std::max(v.max_refined_residual, refined);
      if (!(correction <= max_correction && refined <= residual_tolerance)) ++v.bad_residual;
      if (!store.insert(lifted).second) ++v.duplicates;
    }
  }
  v.solutions = store.size();

  // Closure: every image of every solution under the six maps (with the displacements) is in the set.
  Complex orbit[6 * n];
  std::vector<Complex> missing;
  for (std::size_t i = 0; i < v.solutions; ++i) {
    if (!nine_point_orbit(store[i], p, orbit)) {
      ++v.undefined;
      continue;
    }
    for (int k = 1; k < 6; ++k)
      if (store.find(orbit + k * n) == homotopy::SolutionStore::npos) {
        ++v.not_closed;
        missing.insert(missing.end(), orbit + k * n, orbit + (k + 1) * n);
      }
  }
  // The closure's size: the missing images, then their images in turn, until nothing new appears.
  for (std::size_t i = 0; i < missing.size(); i += n) store.insert(missing.data() + i);
  for (std::size_t i = v.solutions; i < store.size(); ++i) {
    if (!nine_point_orbit(store[i], p, orbit)) continue;
    for (int k = 1; k < 6; ++k) store.insert(orbit + k * n);
  }
  v.closure = store.size();
  return v;
}

NinePointSolveResult solve_nine_point(const NinePointSolveOptions& options) {
  const NinePointStartPair start = random_nine_point_start_pair(options.seed);
  static const NinePointSystem standard;
  static const NinePointEliminatedSystem eliminated;
  const bool elim = options.form == NinePointForm::eliminated;
  const homotopy::System& system = elim ? static_cast<const homotopy::System&>(eliminated) : standard;
  std::vector<Complex> x0 = start.x;
  if (elim) x0.resize(kDyadUnknowns);

  homotopy::MonodromyOptions mono;
  mono.threads = options.threads;
  mono.seed = options.seed;
  mono.time_budget_seconds = options.time_budget_seconds;
  mono.tracker = options.tracker;
  mono.progress = options.progress;

  NinePointSolveResult result;
  const auto begin = std::chrono::steady_clock::now();
  result.monodromy = homotopy::solve_monodromy(system, start.parameters, {x0}, &group_of(options.form), mono);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  result.verification = verify_nine_point_set(options.form, result.monodromy.representatives,
                                              result.monodromy.base_parameters.empty()
                                                  ? start.parameters
                                                  : result.monodromy.base_parameters);
  return result;
}

}  // namespace sixbar::validation
