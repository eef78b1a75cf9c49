#pragma once
// Private to tracker.cc (homotopy/tracker_core.h): the predictor, classical RK4 on dx/dt = -(dH/dx)^{-1} dH/dt
// with the shared step rule (homotopy/step_rule.h), along one straight segment of t.
#include <algorithm>
#include <cmath>

#include "homotopy/step_rule.h"
#include "homotopy/tracker_core.h"

namespace sixbar::homotopy {

// out = dx/dt = -(dH/dx)^{-1} dH/dt at (v, t).
template <class S>
inline bool Tracker::Core<S>::velocity(const S* v, S t, S* out) {
  H.evaluate(v, t, h.data(), hx.data(), ht.data());
  if (!lin->factor(hx.data())) return false;
  for (int i = 0; i < n; ++i) out[i] = -ht[i];
  lin->solve(out);
  for (int i = 0; i < n; ++i)
    if (!is_finite(out[i])) return false;
  return true;
}

// Tracks v along the straight segment from ta to tb with adaptive RK4 steps and Newton correction. A step
// is at most max_step times the segment's length, or times `cap_length` where that is given.
template <class S>
inline PathCode Tracker::Core<S>::track_segment(S* v, S ta, S tb, int budget, double cap_length) {
  const S dT = tb - ta;
  const double L = std::sqrt(abs2(dT));
  t_reached = ta;
  if (L == 0) return PathCode::success;
  const double cap = o.step.max_step * (cap_length > 0 ? cap_length : L);
  double s = 0;
  bool have_k1 = false;
  int used = 0;
  while (s < 1) {
    if (used >= budget || steps + rejected >= o.step.max_steps) return PathCode::too_many_steps;
    if (large_since >= 0 && steps + rejected - large_since >= o.divergence.large_norm_steps)
      return PathCode::too_many_steps;
    const step_rule::Proposal proposal = step_rule::propose(s, step, cap, L);
    const double hs = proposal.fraction;
    const bool last = proposal.last;
    const S t = ta + S(s) * dT;
    const S dt = S(hs) * dT;
    const S t_new = last ? tb : t + dt;
    if (!have_k1) {
      if (!velocity(v, t, k1.data())) return PathCode::newton_failed;
      have_k1 = true;
    }
    // Classical RK4 on dx/dt = -(dH/dx)^{-1} dH/dt.
    const S half = dt * S(0.5), sixth = dt / S(6.0);
    bool ok = true;
    for (int i = 0; i < n; ++i) xp[i] = v[i] + half * k1[i];
    ok = velocity(xp.data(), t + half, k2.data());
    if (ok) {
      for (int i = 0; i < n; ++i) xp[i] = v[i] + half * k2[i];
      ok = velocity(xp.data(), t + half, k3.data());
    }
    if (ok) {
      for (int i = 0; i < n; ++i) xp[i] = v[i] + dt * k3[i];
      ok = velocity(xp.data(), t_new, k4.data());
    }
    double first = 0;
    if (ok) {
      for (int i = 0; i < n; ++i) xp[i] = v[i] + sixth * (k1[i] + S(2.0) * (k2[i] + k3[i]) + k4[i]);
      ok = correct(xp.data(), t_new, first);
    }
    ++used;
    if (ok) {
      std::copy(xp.begin(), xp.end(), v);
      s = last ? 1.0 : s + hs;
      t_reached = t_new;
      ++steps;
      update_weights(v);
      for (int i = 0; i < n; ++i) k1[i] = -ht[i];  // the corrector's last Jacobian, at v up to tolerance
      lin->solve(k1.data());
      const double norm = max_abs(v);
      if (norm > o.divergence.stop_norm) return PathCode::at_infinity;
      if (large_since < 0 && norm > o.divergence.large_norm) large_since = steps + rejected;
      if (before_endgame && o.divergence.stall_ratio > 0 && large_since >= 0 &&
          steps + rejected - large_since >= stall_next) {
        stall_next = steps + rejected - large_since + std::max(1, o.divergence.stall_window / kStallSamples);
        if (stall_test(v, t_new, norm)) return PathCode::at_infinity;
      }
      if (before_endgame && norm > o.divergence.test_norm && divergence_test(v, t_new))
        return PathCode::at_infinity;
      step = step_rule::after_acceptance(hs * L, first, o.step);
    } else {
      ++rejected;
      if (step_rule::too_many_noisy_rejections(noisy, noisy_rejected, o.corrector)) return PathCode::step_too_small;
      step = step_rule::after_rejection(hs * L);
      if (step_rule::too_small(step, path_length, o.step)) return PathCode::step_too_small;
    }
  }
  return PathCode::success;
}

}  // namespace sixbar::homotopy
