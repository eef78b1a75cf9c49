#include "homotopy/tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>
#include <vector>

#include "homotopy/scalar.h"
#include "homotopy/step_rule.h"

namespace sixbar::homotopy {
namespace {

// How the endgame left a path, before the final classification.
enum class Outcome { finite, infinite, failed };

}  // namespace

// The tracking machinery for one scalar type (Complex for the first pass, ComplexDD for the second). All
// vectors are sized once; tracking a path allocates nothing.
template <class S>
struct Tracker::Core {
  const Homotopy& H;
  const TrackerOptions& o;
  const int n;
  const int hc;  // the homogenizing coordinate of a projective homotopy, -1 if affine
  std::unique_ptr<LinearSolverT<S>> lin;
  DenseLU<S> dense;  // for condition numbers, whatever solver the homotopy supplies
  std::vector<S> x, xp, xtry, k1, k2, k3, k4, dx, h, ht, hx, est, est_prev, xdot, candidate;
  std::vector<double> w2;  // squared weights of the scaled norm, max(1, |x_i|^2)
  std::vector<double> valuation, valuation_previous, abs_previous;
  std::vector<int> diverging;  // checkpoints in a row at which coordinate i looked divergent
  std::vector<ComplexDD> v_dd, h_dd;  // residuals in double-double (double core only)
  // The valuation test while tracking: the last sample's |t - t_end| (0: none yet), |x_i|^2, valuations,
  // and how many samples in a row coordinate i looked divergent.
  S t_target;
  bool before_endgame = false;  // the test runs on the path's first segment only
  double sample_distance = 0;
  std::vector<double> sample_abs, sample_valuation;
  std::vector<int> sample_count;
  bool noisy = false;  // this path's corrector has met round-off: residuals in double-double from now on
  int steps = 0, rejected = 0;
  int noisy_rejected = 0;  // steps rejected while the residuals were in double-double
  int large_since = -1;    // steps + rejected when |x| first passed large_norm (-1: not yet)
  // The stall test's samples, one every stall_window / 4 steps: the last four (|t - t_end|, |x|_inf, the
  // largest coordinate's valuation), the oldest at stall_count % 4; how many were taken, and when (in
  // steps past large_norm) the next is due.
  static constexpr int kStallSamples = 4;
  double stall_distance[kStallSamples] = {}, stall_norm[kStallSamples] = {}, stall_val[kStallSamples] = {};
  int stall_count = 0, stall_next = 0;
  double step = 0;         // current step length in |t|
  double path_length = 1;  // |t_start - t_end|
  S t_reached;             // where the last segment stopped
  int cycle = 1;

  Core(const Homotopy& hom, const TrackerOptions& opt, std::unique_ptr<LinearSolverT<S>> solver = nullptr)
      : H(hom), o(opt), n(hom.num_variables()), hc(hom.homogenizing_coordinate()), lin(std::move(solver)), dense(n) {
    if (!lin) {
      if constexpr (std::is_same_v<S, Complex>)
        lin = hom.make_linear_solver();
      else
        lin = hom.make_linear_solver_dd();
    }
    for (auto* v : {&x, &xp, &xtry, &k1, &k2, &k3, &k4, &dx, &h, &ht, &est, &est_prev, &xdot, &candidate}) v->resize(n);
    hx.resize(static_cast<std::size_t>(n) * n);
    w2.assign(n, 1.0);
    valuation.resize(n);
    valuation_previous.resize(n);
    abs_previous.resize(n);
    diverging.resize(n);
    sample_abs.resize(n);
    sample_valuation.resize(n);
    sample_count.resize(n);
    if (kIsDouble) {
      v_dd.resize(n);
      h_dd.resize(n);
    }
  }

  void update_weights(const S* v) {
    for (int i = 0; i < n; ++i) w2[i] = std::max(1.0, abs2(v[i]));
  }
  // The scaled norm max_i |v_i| / max(1, |x_i|) (docs/equations.md §7: a scaled norm).
  double wnorm(const S* v) const {
    double m = 0;
    for (int i = 0; i < n; ++i) m = std::max(m, abs2(v[i]) / w2[i]);
    return std::isfinite(m) ? std::sqrt(m) : std::numeric_limits<double>::infinity();
  }
  double wdistance(const S* a, const S* b) const {
    double m = 0;
    for (int i = 0; i < n; ++i) m = std::max(m, abs2(a[i] - b[i]) / w2[i]);
    return std::isfinite(m) ? std::sqrt(m) : std::numeric_limits<double>::infinity();
  }

  // out = dx/dt = -(dH/dx)^{-1} dH/dt at (v, t).
  bool velocity(const S* v, S t, S* out) {
    H.evaluate(v, t, h.data(), hx.data(), ht.data());
    if (!lin->factor(hx.data())) return false;
    for (int i = 0; i < n; ++i) out[i] = -ht[i];
    lin->solve(out);
    for (int i = 0; i < n; ++i)
      if (!is_finite(out[i])) return false;
    return true;
  }

  // The corrector on H(., t) from v: a chord (simplified Newton) iteration, the Jacobian factored once at
  // the predicted point and reused, so later iterations evaluate H alone. From a predictor within
  // max_first_correction it contracts by about the size of the first update per iteration. On success
  // the solver holds dH/dx and ht dH/dt at the predicted point (the next predictor's first stage reuses
  // them: they differ from the corrected point's by O(first)). first = the first update's scaled norm.
  bool correct(S* v, S t, double& first) {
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

  static constexpr bool kIsDouble = std::is_same_v<S, Complex>;
  bool can_refine_residual() const { return kIsDouble && o.corrector.residual_refinement_below > 0; }

  // h = H(v, t) evaluated in double-double and rounded (v and t are exact in it).
  void residual_in_double_double(const S* v, S t) {
    if constexpr (kIsDouble) {
      for (int i = 0; i < n; ++i) v_dd[i] = ComplexDD(v[i]);
      H.evaluate(v_dd.data(), ComplexDD(t), h_dd.data(), nullptr, nullptr);
      for (int i = 0; i < n; ++i) h[i] = to_double(h_dd[i]);
    }
  }

  // Tracks v along the straight segment from ta to tb with adaptive RK4 steps and Newton correction. A step
  // is at most max_step times the segment's length, or times `cap_length` where that is given.
  PathCode track_segment(S* v, S ta, S tb, int budget, double cap_length = 0) {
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

  // One coordinate at one sample of the valuation test: its valuation v (and v_prev at the sample before),
  // |x_i|^2 now and then, log of the ratio of the two distances to t_end. Divergent when the valuation
  // and the growth log|x_i| / log|t - t_end| are both clearly negative, the valuation is stable and
  // |x_i| > 1 (the scale of the weighted norm; near zero valuations swing wildly).
  bool looks_divergent(double v, double v_prev, double a2, double a2_prev, double log_ratio) const {
    const double growth = 0.5 * std::log(a2 / a2_prev) / log_ratio;
    return v < o.endgame.valuation_infinity && growth < o.endgame.valuation_infinity &&
           std::abs(v - v_prev) < o.endgame.valuation_stability &&
           a2 > 1.0;
  }

  // The valuation test while tracking, at an accepted point v at t beyond divergence.test_norm whose
  // velocity is in k1. True when the path is at infinity.
  bool divergence_test(const S* v, S t) {
    const double d = std::sqrt(abs2(t - t_target));
    if (sample_distance > 0 && d > o.divergence.test_ratio * sample_distance) return false;
    const double log_ratio = sample_distance > 0 ? std::log(d / sample_distance) : 0;
    bool infinite = false;
    for (int i = 0; i < n; ++i) {
      const double a2 = abs2(v[i]);
      const double val = a2 < 1e-300 ? 1.0 : real_part((t - t_target) * k1[i] * conj_of(v[i])) / a2;
      const bool diverges = sample_distance > 0 && sample_abs[i] > 0 &&
                            looks_divergent(val, sample_valuation[i], a2, sample_abs[i], log_ratio);
      sample_count[i] = diverges ? sample_count[i] + 1 : 0;
      infinite = infinite || sample_count[i] >= o.divergence.test_samples;
      sample_valuation[i] = val;
      sample_abs[i] = a2;
    }
    sample_distance = d;
    return infinite;
  }

  // The stall test (TrackerOptions::divergence.stall_ratio) at an accepted point v at t with |x|_inf = norm, whose
  // velocity is in k1, against the sample taken stall_window steps before (a sliding window, sampled every
  // quarter of it). True when the path is at infinity.
  bool stall_test(const S* v, S t, double norm) {
    const double d = std::sqrt(abs2(t - t_target));
    int largest = 0;
    for (int i = 1; i < n; ++i)
      if (abs2(v[i]) > abs2(v[largest])) largest = i;
    const double a2 = abs2(v[largest]);
    const double val = real_part((t - t_target) * k1[largest] * conj_of(v[largest])) / a2;
    const int oldest = stall_count % kStallSamples;
    const double d0 = stall_distance[oldest], n0 = stall_norm[oldest];
    bool stalled = false;
    if (stall_count >= kStallSamples && d < d0 && norm > n0 && norm > o.divergence.large_norm &&
        d > o.divergence.stall_ratio * d0) {
      const double growth = std::log(norm / n0) / std::log(d / d0);
      stalled = val < o.divergence.stall_valuation && std::abs(growth - val) < o.divergence.stall_tolerance &&
                std::abs(stall_val[oldest] - val) < o.divergence.stall_tolerance;
    }
    stall_distance[oldest] = d;
    stall_norm[oldest] = norm;
    stall_val[oldest] = val;
    ++stall_count;
    return stalled;
  }

  // Newton refinement at t; true when the updates shrink quadratically below `tolerance`, or stop
  // contracting while they and the one before are below `noise_floor` (TrackerOptions::precision.refine_noise_below).
  bool newton_refine(S* v, S t, double tolerance, int max_iterations, double noise_floor = 0) {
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
  bool mixed_refine(S t, double tolerance, int max_iterations) {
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

  // The Cauchy endgame (Morgan, Sommese & Wampler 1992): from v at t_end + rel D, loop around t_end on a
  // polygon of cauchy_samples chords until v returns after c loops; the mean of the samples is x(t_end) by
  // the trapezoid rule for Cauchy's integral formula in s = (t - t_end)^(1/c).
  bool cauchy(S* v, S t_end, S D, double rel, S* out, int& c) {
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
  bool valuations(S t, S t_end, double* out) {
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

  // |x_i|^2 in the coordinates the tests for divergence judge: affine ones x_i / x_0 when the homotopy is
  // projective (x_0 itself counts as 1, never divergent).
  double test_abs2(int i) const {
    if (hc < 0) return abs2(x[i]);
    return i == hc ? 1.0 : abs2(x[i]) / abs2(x[hc]);
  }
  double test_max_abs() const {
    double m = 0;
    for (int i = 0; i < n; ++i) m = std::max(m, test_abs2(i));
    return std::sqrt(m);
  }

  // max_i |H_i(v, t)| and the condition number of J = dH/dx (homotopy::condition_number: the 1-norm one,
  // floored at ||J||_1 = 1).
  void measure(const S* v, S t, double& residual, double& condition) {
    H.evaluate(v, t, h.data(), hx.data(), nullptr);
    residual = 0;
    for (int i = 0; i < n; ++i) residual = std::max(residual, abs2(h[i]));
    residual = std::sqrt(residual);
    condition = condition_number(dense, hx.data(), dx.data());
    if constexpr (kIsDouble)
      if (hc >= 0) H.endpoint_condition(v, condition);  // Homotopy::endpoint_condition
  }

  double max_abs(const S* v) const {
    double m = 0;
    for (int i = 0; i < n; ++i) m = std::max(m, abs2(v[i]));
    return std::sqrt(m);
  }
  double max_abs() const { return max_abs(x.data()); }

  // Tracks x from t_start to t_end: to the start of the endgame, then checkpoint by checkpoint. On
  // `finite`, x holds the endpoint at t_end and `cycle` its winding number; otherwise x and t_reached hold
  // the last point reached. `code` is set on `failed`.
  // first_step > 0 and start_noisy continue a path tracked elsewhere (Tracker::resume).
  Outcome run(S t_start, S t_end, PathCode& code, double first_step = 0, bool start_noisy = false) {
    steps = rejected = noisy_rejected = 0;
    large_since = -1;
    stall_count = stall_next = 0;
    cycle = 1;
    noisy = start_noisy;
    t_target = t_end;
    sample_distance = 0;
    std::fill(sample_count.begin(), sample_count.end(), 0);
    update_weights(x.data());
    const S D = t_start - t_end;
    path_length = std::sqrt(abs2(D));
    step = first_step > 0 ? first_step : o.step.initial_step * path_length;
    t_reached = t_start;
    if (path_length == 0) return Outcome::finite;
    double rel = o.endgame.start;
    before_endgame = true;
    code = track_segment(x.data(), t_start, t_end + S(rel) * D, o.step.max_steps);
    before_endgame = false;
    if (code == PathCode::at_infinity) return Outcome::infinite;  // past stop_norm or the valuation test
    if (code != PathCode::success) return Outcome::failed;
    bool have_previous = false, have_est = false, have_candidate = false;
    int attempts = 0;
    const double log_ratio = std::log(o.endgame.ratio);
    for (int i = 0; i < n; ++i) diverging[i] = 0;
    for (;;) {
      const S t = t_end + S(rel) * D;
      if (test_max_abs() > o.endgame.max_norm) return Outcome::infinite;
      if (!valuations(t, t_end, valuation.data())) {
        code = PathCode::newton_failed;
        return Outcome::failed;
      }
      // A coordinate diverges when both its derivative valuation and its growth since the last checkpoint
      // (log |x_i| against log |t - t_end|) are clearly negative, the valuation is stable and |x_i| > 1 (the
      // scale of the weighted norm), at two checkpoints in a row. A finite path cannot keep that up as
      // t -> t_end, its valuations go to >= 0; the size test keeps a coordinate that has just passed close
      // to zero (where valuations swing wildly) from counting as divergent.
      bool finite_looking = true, infinite = false;
      for (int i = 0; i < n; ++i) {
        const double v = valuation[i];
        finite_looking = finite_looking && v > o.endgame.valuation_infinity;
        const double a2 = test_abs2(i);
        const bool d = have_previous && abs_previous[i] > 0 &&
                       looks_divergent(v, valuation_previous[i], a2, abs_previous[i], log_ratio);
        diverging[i] = d ? diverging[i] + 1 : 0;
        infinite = infinite || diverging[i] >= 2;
        valuation_previous[i] = v;
        abs_previous[i] = a2;
      }
      have_previous = true;
      const bool decide = rel <= o.endgame.decision_radius;
      // A smooth endpoint: track straight to t_end within a small budget. Its steps are capped as on the
      // whole path, not as on this short segment: where the endgame starts at 1e-6 or 1e-12 of the path,
      // the segment's own cap (a quarter of it) cost four steps for nothing (docs/benchmarks.md, "Twelfth
      // session").
      if (finite_looking && attempts < o.endgame.max_finish_attempts) {
        ++attempts;
        std::copy(x.begin(), x.end(), xtry.begin());
        const double saved_step = step;
        if (track_segment(xtry.data(), t, t_end, o.endgame.finish_max_steps, path_length) == PathCode::success) {
          double residual = 0, condition = 0;
          // Any condition passes an infinite finish_condition (refinement measures the endpoint anyway).
          if (std::isfinite(o.endgame.finish_condition)) measure(xtry.data(), t_end, residual, condition);
          if (condition <= o.endgame.finish_condition) {
            std::copy(xtry.begin(), xtry.end(), x.begin());
            t_reached = t_end;
            return Outcome::finite;
          }
          // Ill-conditioned at t_end: possibly singular, so the Cauchy endgame measures it; the point
          // stays the fallback should the endgame end undecided.
          std::copy(xtry.begin(), xtry.end(), candidate.begin());
          have_candidate = true;
        }
        step = saved_step;
      }
      if (decide && infinite) return Outcome::infinite;
      if (decide && finite_looking) {  // a singular endpoint: Cauchy estimates until two agree
        int c = 1;
        if (cauchy(x.data(), t_end, D, rel, est.data(), c)) {
          if (have_est && wdistance(est.data(), est_prev.data()) < o.endgame.cauchy_agreement &&
              plausible(est.data(), t_end)) {
            std::copy(est.begin(), est.end(), x.begin());
            cycle = c;
            t_reached = t_end;
            return Outcome::finite;
          }
          std::swap(est, est_prev);
          have_est = true;
          cycle = c;
        }
      }
      const double next = rel * o.endgame.ratio;
      PathCode seg = next < o.endgame.min_radius ? PathCode::step_too_small
                                                  : track_segment(x.data(), t, t_end + S(next) * D, o.step.max_steps);
      if (seg == PathCode::at_infinity) return Outcome::infinite;
      if (seg != PathCode::success) {
        if (have_est && plausible(est_prev.data(), t_end)) {  // the last Cauchy estimate is the best there is
          std::copy(est_prev.begin(), est_prev.end(), x.begin());
          t_reached = t_end;
          return Outcome::finite;
        }
        if (have_candidate) {  // an ill-conditioned endpoint reached by tracking: refinement classifies it
          std::copy(candidate.begin(), candidate.end(), x.begin());
          t_reached = t_end;
          return Outcome::finite;
        }
        if (test_max_abs() > std::sqrt(o.endgame.max_norm)) return Outcome::infinite;
        code = seg;
        return Outcome::failed;
      }
      rel = next;
    }
  }

  // A Cauchy estimate is a finite endpoint only if H nearly vanishes there (the mean of a divergent
  // path's samples is not).
  bool plausible(const S* v, S t_end) {
    H.evaluate(v, t_end, h.data(), nullptr, nullptr);
    double m = 0, scale = 1;
    for (int i = 0; i < n; ++i) m = std::max(m, abs2(h[i])), scale = std::max(scale, abs2(v[i]));
    return std::sqrt(m) < o.endgame.singular_residual * std::sqrt(scale);
  }
};

Tracker::Tracker(const Homotopy& h, TrackerOptions options)
    : homotopy_(h), options_(options), core_(std::make_unique<Core<Complex>>(h, options_)),
      core_dd_(std::make_unique<Core<ComplexDD>>(h, options_)) {
  options_.validate();
}

Tracker::Tracker(const Homotopy& h, TrackerOptions options, std::unique_ptr<LinearSolver> solver)
    : homotopy_(h), options_(options), core_(std::make_unique<Core<Complex>>(h, options_, std::move(solver))),
      core_dd_(std::make_unique<Core<ComplexDD>>(h, options_)) {
  options_.validate();
}

Tracker::~Tracker() = default;

PathResult Tracker::refine(const Complex* x, Complex t) {
  const int n = homotopy_.num_variables();
  PathResult r;
  r.x.assign(x, x + n);
  r.t = t;
  Core<Complex>& c = *core_;
  std::copy(x, x + n, c.xtry.begin());
  bool converged = c.newton_refine(c.xtry.data(), t, options_.precision.refine_tolerance, 4);
  if (converged) std::copy(c.xtry.begin(), c.xtry.end(), r.x.begin());
  c.measure(r.x.data(), t, r.residual, r.condition);
  if (!converged || r.condition > options_.precision.verify_condition) {
    // Ill-conditioned, or a residual that vanished in double by luck (near a multiple root): Newton in
    // double-double decides, converging quadratically at a nonsingular root only (docs/equations.md §7). It starts
    // from iterative refinement (residuals in double-double, the double LU that measure left: a tenth of
    // the cost of a double-double Jacobian and its LU an iteration), so that at a nonsingular root its first
    // update is already below the tolerance. The double LU cannot judge: at a solution on a degenerate
    // component (four barred pivots equal) its rounding reads as condition 1e13 and the refinement
    // converged there, where the double-double Jacobian is singular (docs/benchmarks.md, "Tenth session").
    const double tolerance = 1e-3 * options_.precision.refine_tolerance;
    Core<ComplexDD>& d = *core_dd_;
    bool refined = false;
    if (std::isfinite(r.condition)) {
      for (int i = 0; i < n; ++i) c.v_dd[i] = ComplexDD(r.x[i]);
      c.update_weights(r.x.data());
      refined = c.mixed_refine(t, tolerance, 10);
    }
    for (int i = 0; i < n; ++i) d.xtry[i] = refined ? c.v_dd[i] : ComplexDD(r.x[i]);
    converged = d.newton_refine(d.xtry.data(), ComplexDD(t), tolerance, 6, options_.precision.refine_noise_below);
    if (converged) {
      for (int i = 0; i < n; ++i) r.x[i] = to_double(d.xtry[i]);
      c.measure(r.x.data(), t, r.residual, r.condition);
    }
  }
  r.code = converged && r.condition < options_.precision.max_condition ? PathCode::success : PathCode::singular;
  return r;
}

PathResult Tracker::track(const Complex* x_start, Complex t_start, Complex t_end) {
  const int n = homotopy_.num_variables();
  Core<Complex>& c = *core_;
  std::copy(x_start, x_start + n, c.x.begin());
  PathCode code = PathCode::success;
  const Outcome out = c.run(t_start, t_end, code);
  PathResult r = conclude(static_cast<int>(out), code, c.x.data(), c.t_reached, c.steps, c.rejected, c.cycle,
                          x_start, t_start, t_end);
  const bool again_too =
      r.code == PathCode::singular || (r.code == PathCode::at_infinity && options_.endgame.deep_at_infinity);
  if (!again_too || !(options_.endgame.deep_decision_radius > 0)) return r;
  // Once more with the deep endgame (TrackerOptions::endgame.deep_decision_radius); the cores read options_.
  const TrackerOptions saved = options_;
  options_.endgame.decision_radius = std::min(options_.endgame.decision_radius, options_.endgame.deep_decision_radius);
  options_.endgame.min_radius = std::min(options_.endgame.min_radius, options_.endgame.deep_min_radius);
  options_.step.min_step = std::min(options_.step.min_step, options_.endgame.deep_min_step);
  options_.precision.double_double_pass = false;  // a deep path that fails keeps its first result
  std::copy(x_start, x_start + n, c.x.begin());
  code = PathCode::success;
  const Outcome deep = c.run(t_start, t_end, code);
  PathResult again = conclude(static_cast<int>(deep), code, c.x.data(), c.t_reached, c.steps, c.rejected, c.cycle,
                              x_start, t_start, t_end);
  options_ = saved;
  again.steps += r.steps;
  again.rejected_steps += r.rejected_steps;
  if (is_success(again.code)) return again;
  r.steps = again.steps;
  r.rejected_steps = again.rejected_steps;
  return r;
}

PathResult Tracker::resume(const Complex* x, Complex t_start, Complex t_end, double step, bool noisy) {
  const int n = homotopy_.num_variables();
  Core<Complex>& c = *core_;
  std::copy(x, x + n, c.x.begin());
  PathCode code = PathCode::success;
  const Outcome out = c.run(t_start, t_end, code, step, noisy);
  return conclude(static_cast<int>(out), code, c.x.data(), c.t_reached, c.steps, c.rejected, c.cycle, x, t_start,
                  t_end);
}

PathResult Tracker::after_failure(const Complex* x, Complex t, PathCode code, int steps, int rejected,
                                  const Complex* x_start, Complex t_start, Complex t_end) {
  return conclude(static_cast<int>(Outcome::failed), code, x, t, steps, rejected, 1, x_start, t_start, t_end);
}

PathResult Tracker::conclude(int outcome, PathCode code, const Complex* x, Complex t_reached, int steps,
                             int rejected, int cycle, const Complex* x_start, Complex t_start, Complex t_end) {
  const int n = homotopy_.num_variables();
  Core<Complex>& c = *core_;
  Outcome out = static_cast<Outcome>(outcome);
  std::vector<Complex> xe(x, x + n);
  bool used_dd = false;
  if (out == Outcome::failed && options_.precision.double_double_pass) {
    Core<ComplexDD>& d = *core_dd_;
    const bool resume = options_.precision.double_double_resume && t_reached != t_start;
    const Complex* from = resume ? xe.data() : x_start;
    const Complex t_from = resume ? t_reached : t_start;
    for (int i = 0; i < n; ++i) d.x[i] = ComplexDD(from[i]);
    // Polish the start point in double-double, which x^d = 1 roots of unity in double are not.
    d.newton_refine(d.x.data(), ComplexDD(t_from), 1e-24, 3);
    PathCode code_dd = PathCode::success;
    const Outcome out_dd = d.run(ComplexDD(t_from), ComplexDD(t_end), code_dd);
    used_dd = true;
    steps += d.steps;
    rejected += d.rejected;
    if (out_dd != Outcome::failed) {
      out = out_dd;
      cycle = d.cycle;
      t_reached = to_double(d.t_reached);
      for (int i = 0; i < n; ++i) xe[i] = to_double(d.x[i]);
    }
  }
  PathResult r;
  if (out == Outcome::finite) {
    r = refine(xe.data(), t_end);  // a nonsingular endpoint is kept whatever the endgame's loop count
    if (is_success(r.code)) cycle = 1;
    if (cycle > 1) r.code = PathCode::singular;
  } else {
    r.x = std::move(xe);
    r.t = t_reached;
    c.measure(r.x.data(), r.t, r.residual, r.condition);
    r.code = out == Outcome::finite ? PathCode::singular : out == Outcome::infinite ? PathCode::at_infinity : code;
  }
  r.steps = steps;
  r.rejected_steps = rejected;
  r.cycle_number = cycle;
  r.used_double_double = used_dd;
  return r;
}

}  // namespace sixbar::homotopy
