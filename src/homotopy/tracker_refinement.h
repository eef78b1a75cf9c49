#pragma once
// Private to tracker.cc (homotopy/tracker_core.h): Newton refinement at an endpoint (in double, and iterative
// refinement with double-double residuals) and the endpoint's residual and condition number.
#include <algorithm>
#include <cmath>
#include <limits>

#include "homotopy/tracker_core.h"

namespace sixbar::homotopy {

// Newton refinement at t; true when the updates shrink quadratically below `tolerance`, or stop
// contracting while they and the one before are below `noise_floor` (TrackerOptions::precision.refine_noise_below).
template <class S>
inline bool Tracker::Core<S>::newton_refine(S* v, S t, double tolerance, int max_iterations, double noise_floor) {
  double previous = std::numeric_limits<double>::infinity();
  update_weights(v);
  for (int j = 0; j < max_iterations; ++j) {
    H.evaluate(v, t, h.data(), hx.data(), nullptr);
    if (!lin->factor(hx.data())) return false;
    for (int i = 0; i < n; ++i) dx[i] = -h[i];
    lin->solve(dx.data());
    const double e = wnorm(dx.data());
    if (!(e < std::numeric_limits<double>::infinity())) return false;
    if (j > 0 && e > 0.25 * previous && e > tolerance) {
      if (std::max(e, previous) >= noise_floor) return false;  // linear (singular) or no convergence
      for (int i = 0; i < n; ++i) v[i] += dx[i];
      return true;  // at the noise floor
    }
    for (int i = 0; i < n; ++i) v[i] += dx[i];
    if (e < tolerance) return true;
    previous = e;
  }
  return false;
}

// Newton's method with residuals in double-double and the double LU of dH/dx that `dense` holds
// (measure), on v_dd at t (double core only): iterative refinement, converging linearly at the rate
// cond(dH/dx) times the Jacobian's error in double. True when the updates contract below `tolerance`.
template <class S>
inline bool Tracker::Core<S>::mixed_refine(S t, double tolerance, int max_iterations) {
  if constexpr (kIsDouble) {
    double previous = std::numeric_limits<double>::infinity();
    for (int j = 0; j < max_iterations; ++j) {
      H.evaluate(v_dd.data(), ComplexDD(t), h_dd.data(), nullptr, nullptr);
      for (int i = 0; i < n; ++i) dx[i] = -to_double(h_dd[i]);
      dense.solve(dx.data());
      const double e = wnorm(dx.data());
      if (!(e < 0.25 * previous)) return false;  // not contracting, or not finite
      for (int i = 0; i < n; ++i) v_dd[i] += ComplexDD(dx[i]);
      if (e < tolerance) return true;
      previous = e;
    }
  }
  (void)t, (void)tolerance, (void)max_iterations;
  return false;
}

// max_i |H_i(v, t)| and the condition number of J = dH/dx (homotopy::condition_number: the 1-norm one,
// floored at ||J||_1 = 1).
template <class S>
inline void Tracker::Core<S>::measure(const S* v, S t, double& residual, double& condition) {
  H.evaluate(v, t, h.data(), hx.data(), nullptr);
  residual = 0;
  for (int i = 0; i < n; ++i) residual = std::max(residual, abs2(h[i]));
  residual = std::sqrt(residual);
  condition = condition_number(dense, hx.data(), dx.data());
  if constexpr (kIsDouble)
    if (hc >= 0) H.endpoint_condition(v, condition);  // Homotopy::endpoint_condition
}

}  // namespace sixbar::homotopy
