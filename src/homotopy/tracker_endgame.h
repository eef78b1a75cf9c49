#pragma once
// Private to tracker.cc (homotopy/tracker_core.h): the endgame: a path tracked to the endgame's start, then
// checkpoint by checkpoint with the valuations, the finish to t_end and the Cauchy endgame.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "homotopy/tracker_core.h"

namespace sixbar::homotopy {

// Tracks x from t_start to t_end: to the start of the endgame, then checkpoint by checkpoint. On
// `finite`, x holds the endpoint at t_end and `cycle` its winding number; otherwise x and t_reached hold
// the last point reached. `code` is set on `failed`.
// first_step > 0 and start_noisy continue a path tracked elsewhere (Tracker::resume).
template <class S>
inline tracking::Outcome Tracker::Core<S>::run(S t_start, S t_end, PathCode& code, double first_step, bool start_noisy) {
  begin_path(t_start, t_end, first_step, start_noisy);
  const S D = t_start - t_end;
  if (path_length == 0) return Outcome::finite;
  double rel = o.endgame.start;
  before_endgame = true;
  code = track_segment(x.data(), t_start, t_end + S(rel) * D, o.step.max_steps);
  before_endgame = false;
  if (code == PathCode::at_infinity) return Outcome::infinite;  // past stop_norm or the valuation test
  if (code != PathCode::success) return Outcome::failed;
  Endgame e;
  const double log_ratio = std::log(o.endgame.ratio);
  for (int i = 0; i < n; ++i) diverging[i] = 0;
  for (;;) {
    const S t = t_end + S(rel) * D;
    if (test_max_abs() > o.endgame.max_norm) return Outcome::infinite;
    if (!valuations(t, t_end, valuation.data())) {
      code = PathCode::newton_failed;
      return Outcome::failed;
    }
    const Verdict verdict = checkpoint_verdict(log_ratio, e.have_previous);
    e.have_previous = true;
    const bool decide = rel <= o.endgame.decision_radius;
    if (verdict.finite_looking && e.attempts < o.endgame.max_finish_attempts) {
      ++e.attempts;
      if (finish(t, t_end, e)) return Outcome::finite;
    }
    if (decide && verdict.infinite) return Outcome::infinite;
    if (decide && verdict.finite_looking && cauchy_agrees(t_end, D, rel, e)) return Outcome::finite;
    const double next = rel * o.endgame.ratio;
    PathCode seg = next < o.endgame.min_radius ? PathCode::step_too_small
                                                : track_segment(x.data(), t, t_end + S(next) * D, o.step.max_steps);
    if (seg == PathCode::at_infinity) return Outcome::infinite;
    if (seg != PathCode::success) return after_failed_segment(seg, t_end, e, code);
    rel = next;
  }
}

// The per-path state that run() resets, and the first step: first_step where given, else initial_step of
// the path's length.
template <class S>
inline void Tracker::Core<S>::begin_path(S t_start, S t_end, double first_step, bool start_noisy) {
  steps = rejected = noisy_rejected = 0;
  large_since = -1;
  stall_count = stall_next = 0;
  cycle = 1;
  noisy = start_noisy;
  t_target = t_end;
  sample_distance = 0;
  std::fill(sample_count.begin(), sample_count.end(), 0);
  update_weights(x.data());
  path_length = std::sqrt(abs2(t_start - t_end));
  step = first_step > 0 ? first_step : o.step.initial_step * path_length;
  t_reached = t_start;
}

// A coordinate diverges when both its derivative valuation and its growth since the last checkpoint
// (log |x_i| against log |t - t_end|) are clearly negative, the valuation is stable and |x_i| > 1 (the
// scale of the weighted norm), at two checkpoints in a row. A finite path cannot keep that up as
// t -> t_end, its valuations go to >= 0; the size test keeps a coordinate that has just passed close
// to zero (where valuations swing wildly) from counting as divergent. Reads `valuation`, updates the
// previous checkpoint's samples.
template <class S>
inline typename Tracker::Core<S>::Verdict Tracker::Core<S>::checkpoint_verdict(double log_ratio, bool have_previous) {
  Verdict verdict{true, false};
  for (int i = 0; i < n; ++i) {
    const double v = valuation[i];
    verdict.finite_looking = verdict.finite_looking && v > o.endgame.valuation_infinity;
    const double a2 = test_abs2(i);
    const bool d = have_previous && abs_previous[i] > 0 &&
                   looks_divergent(v, valuation_previous[i], a2, abs_previous[i], log_ratio);
    diverging[i] = d ? diverging[i] + 1 : 0;
    verdict.infinite = verdict.infinite || diverging[i] >= 2;
    valuation_previous[i] = v;
    abs_previous[i] = a2;
  }
  return verdict;
}

// A smooth endpoint: track straight from t to t_end within a small budget; true when that lands at a
// point conditioned within finish_condition (then x holds it). Its steps are capped as on the whole path,
// not as on this short segment: where the endgame starts at 1e-6 or 1e-12 of the path, the segment's own
// cap (a quarter of it) cost four steps for nothing (docs/benchmarks.md, "Twelfth session").
template <class S>
inline bool Tracker::Core<S>::finish(S t, S t_end, Endgame& e) {
  std::copy(x.begin(), x.end(), xtry.begin());
  const double saved_step = step;
  if (track_segment(xtry.data(), t, t_end, o.endgame.finish_max_steps, path_length) == PathCode::success) {
    double residual = 0, condition = 0;
    // Any condition passes an infinite finish_condition (refinement measures the endpoint anyway).
    if (std::isfinite(o.endgame.finish_condition)) measure(xtry.data(), t_end, residual, condition);
    if (condition <= o.endgame.finish_condition) {
      std::copy(xtry.begin(), xtry.end(), x.begin());
      t_reached = t_end;
      return true;
    }
    // Ill-conditioned at t_end: possibly singular, so the Cauchy endgame measures it; the point
    // stays the fallback should the endgame end undecided.
    std::copy(xtry.begin(), xtry.end(), candidate.begin());
    e.have_candidate = true;
  }
  step = saved_step;
  return false;
}

// A singular endpoint: one more Cauchy estimate from x at t_end + rel D; true when it agrees with the
// last one (then x holds it and `cycle` its loop count).
template <class S>
inline bool Tracker::Core<S>::cauchy_agrees(S t_end, S D, double rel, Endgame& e) {
  int c = 1;
  if (!cauchy(x.data(), t_end, D, rel, est.data(), c)) return false;
  if (e.have_est && wdistance(est.data(), est_prev.data()) < o.endgame.cauchy_agreement &&
      plausible(est.data(), t_end)) {
    std::copy(est.begin(), est.end(), x.begin());
    cycle = c;
    t_reached = t_end;
    return true;
  }
  std::swap(est, est_prev);
  e.have_est = true;
  cycle = c;
  return false;
}

// The endgame's segment to the next checkpoint failed with `seg`: the last Cauchy estimate, else the
// ill-conditioned point the finish reached, else at infinity when x is large, else failed.
template <class S>
inline tracking::Outcome Tracker::Core<S>::after_failed_segment(PathCode seg, S t_end, const Endgame& e, PathCode& code) {
  if (e.have_est && plausible(est_prev.data(), t_end)) {  // the last Cauchy estimate is the best there is
    std::copy(est_prev.begin(), est_prev.end(), x.begin());
    t_reached = t_end;
    return Outcome::finite;
  }
  if (e.have_candidate) {  // an ill-conditioned endpoint reached by tracking: refinement classifies it
    std::copy(candidate.begin(), candidate.end(), x.begin());
    t_reached = t_end;
    return Outcome::finite;
  }
  if (test_max_abs() > std::sqrt(o.endgame.max_norm)) return Outcome::infinite;
  code = seg;
  return Outcome::failed;
}

// The Cauchy endgame (Morgan, Sommese & Wampler 1992): from v at t_end + rel D, loop around t_end on a
// polygon of cauchy_samples chords until v returns after c loops; the mean of the samples is x(t_end) by
// the trapezoid rule for Cauchy's integral formula in s = (t - t_end)^(1/c).
template <class S>
inline bool Tracker::Core<S>::cauchy(S* v, S t_end, S D, double rel, S* out, int& c) {
  const int m = o.endgame.cauchy_samples;
  std::copy(v, v + n, xtry.begin());  // the starting point
  for (int i = 0; i < n; ++i) out[i] = S(0.0);
  S t_prev = t_end + S(rel) * D;
  for (int loop = 1; loop <= o.endgame.max_cycle_number; ++loop) {
    for (int j = 1; j <= m; ++j) {
      const double angle = 2 * std::numbers::pi * static_cast<double>(j) / m;
      const S t_next = t_end + S(rel) * D * S(Complex(std::cos(angle), std::sin(angle)));
      if (track_segment(v, t_prev, t_next, o.step.max_steps) != PathCode::success) return false;
      t_prev = t_next;
      for (int i = 0; i < n; ++i) out[i] += v[i];
    }
    if (wdistance(v, xtry.data()) < 1e-6) {
      c = loop;
      const S inv(1.0 / static_cast<double>(m * loop));
      for (int i = 0; i < n; ++i) out[i] *= inv;
      return true;
    }
  }
  return false;
}

// valuation[i] = Re((t - t_end) x_i' / x_i): the exponent w of x_i ~ (t - t_end)^w, negative when x_i
// diverges, zero for a finite nonzero limit, positive when x_i goes to zero. False if x' is unavailable.
template <class S>
inline bool Tracker::Core<S>::valuations(S t, S t_end, double* out) {
  if (!velocity(x.data(), t, xdot.data())) return false;
  const S dt = t - t_end;
  for (int i = 0; i < n; ++i) {
    const double a2 = abs2(x[i]);
    out[i] = a2 < 1e-300 ? 1.0 : real_part(dt * xdot[i] * conj_of(x[i])) / a2;
  }
  if (hc >= 0) {  // of the affine coordinates x_i / x_0 (Homotopy::homogenizing_coordinate)
    const double w0 = out[hc];
    for (int i = 0; i < n; ++i) out[i] -= w0;
  }
  return true;
}

// A Cauchy estimate is a finite endpoint only if H nearly vanishes there (the mean of a divergent
// path's samples is not).
template <class S>
inline bool Tracker::Core<S>::plausible(const S* v, S t_end) {
  H.evaluate(v, t_end, h.data(), nullptr, nullptr);
  double m = 0, scale = 1;
  for (int i = 0; i < n; ++i) m = std::max(m, abs2(h[i])), scale = std::max(scale, abs2(v[i]));
  return std::sqrt(m) < o.endgame.singular_residual * std::sqrt(scale);
}

}  // namespace sixbar::homotopy
