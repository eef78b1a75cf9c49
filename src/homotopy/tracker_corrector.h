#pragma once
// Private to tracker.cc (homotopy/tracker_core.h): the chord corrector after each predictor step, with residuals in
// double-double once round-off shows.
#include <algorithm>
#include <limits>

#include "homotopy/tracker_core.h"

namespace sixbar::homotopy {

// The corrector on H(., t) from v: a chord (simplified Newton) iteration, the Jacobian factored once at
// the predicted point and reused, so later iterations evaluate H alone. From a predictor within
// max_first_correction it contracts by about the size of the first update per iteration. On success
// the solver holds dH/dx and ht dH/dt at the predicted point (the next predictor's first stage reuses
// them: they differ from the corrected point's by O(first)). first = the first update's scaled norm.
template <class S>
inline bool Tracker::Core<S>::correct(S* v, S t, double& first) {
  double previous = 0;
  bool refined = false;  // the residual is evaluated in double-double (residual_refinement_below)
  for (int j = 0; j < o.corrector.max_iterations; ++j) {
    if (j == 0) {
      H.evaluate(v, t, h.data(), hx.data(), ht.data());
      if (!lin->factor(hx.data())) return false;
      // Once round-off showed, the first update too is computed from an exact residual: it steers the
      // step size, and noise in it above predictor_target would shrink the step for nothing.
      if (noisy) residual_in_double_double(v, t);
    } else if (refined || noisy) {
      residual_in_double_double(v, t);
    } else {
      H.evaluate(v, t, h.data(), nullptr, nullptr);
    }
    for (int i = 0; i < n; ++i) dx[i] = -h[i];
    lin->solve(dx.data());
    const double e = wnorm(dx.data());
    if (!(e < std::numeric_limits<double>::infinity())) return false;
    for (int i = 0; i < n; ++i) v[i] += dx[i];
    if (j == 0) {
      first = e;
      if (e > o.step.max_first_correction) return false;  // too far from the path: a jump is likely
    } else if (e > 0.25 * previous) {
      if (std::max(e, previous) < o.corrector.accept_noise_below) return true;  // at the noise floor
      // Not contracting like Newton near a regular point: round-off in the residual, when the updates
      // are already tiny (then one more try with an exact residual), else a real failure.
      if (!can_refine_residual() || refined || noisy || e >= o.corrector.residual_refinement_below) return false;
      refined = noisy = true;
      previous = std::numeric_limits<double>::infinity();
      continue;
    }
    if (e < o.corrector.tolerance) return true;
    previous = e;
  }
  return false;
}

// h = H(v, t) evaluated in double-double and rounded (v and t are exact in it).
template <class S>
inline void Tracker::Core<S>::residual_in_double_double(const S* v, S t) {
  if constexpr (kIsDouble) {
    for (int i = 0; i < n; ++i) v_dd[i] = ComplexDD(v[i]);
    H.evaluate(v_dd.data(), ComplexDD(t), h_dd.data(), nullptr, nullptr);
    for (int i = 0; i < n; ++i) h[i] = to_double(h_dd[i]);
  }
}

}  // namespace sixbar::homotopy
