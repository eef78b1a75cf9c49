#pragma once
// Private to tracker.cc: Tracker's machinery for one scalar type, its state and the small norms. The
// members are defined, one concern a header, in tracker_predictor.h (the RK4 step along a segment),
// tracker_corrector.h (the chord corrector), tracker_divergence.h (the tests for divergence while
// tracking), tracker_refinement.h (Newton at the endpoint and its measures) and tracker_endgame.h (the
// endgame). All of them are inline and compiled in tracker.cc alone, so that each path's arithmetic is
// contracted (FMA) as one unit, as LockstepTracker's lanes must follow it bitwise.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

#include "homotopy/linear_solver.h"
#include "homotopy/scalar.h"
#include "homotopy/tracker.h"

namespace sixbar::homotopy {
namespace tracking {

// How the endgame left a path, before the final classification.
enum class Outcome { finite, infinite, failed };

}  // namespace tracking

// The tracking machinery for one scalar type (Complex for the first pass, ComplexDD for the second). All
// vectors are sized once; tracking a path allocates nothing.
template <class S>
struct Tracker::Core {
  using Outcome = tracking::Outcome;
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


  static constexpr bool kIsDouble = std::is_same_v<S, Complex>;
  bool can_refine_residual() const { return kIsDouble && o.corrector.residual_refinement_below > 0; }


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

  double max_abs(const S* v) const {
    double m = 0;
    for (int i = 0; i < n; ++i) m = std::max(m, abs2(v[i]));
    return std::sqrt(m);
  }
  double max_abs() const { return max_abs(x.data()); }

  // The predictor (tracker_predictor.h).
  bool velocity(const S* v, S t, S* out);
  PathCode track_segment(S* v, S ta, S tb, int budget, double cap_length = 0);
  // The corrector (tracker_corrector.h).
  bool correct(S* v, S t, double& first);
  void residual_in_double_double(const S* v, S t);
  // The tests for divergence while tracking (tracker_divergence.h).
  bool looks_divergent(double v, double v_prev, double a2, double a2_prev, double log_ratio) const;
  bool divergence_test(const S* v, S t);
  bool stall_test(const S* v, S t, double norm);
  // Newton at an endpoint and its measures (tracker_refinement.h).
  bool newton_refine(S* v, S t, double tolerance, int max_iterations, double noise_floor = 0);
  bool mixed_refine(S t, double tolerance, int max_iterations);
  void measure(const S* v, S t, double& residual, double& condition);
  // The endgame (tracker_endgame.h).
  tracking::Outcome run(S t_start, S t_end, PathCode& code, double first_step = 0, bool start_noisy = false);
  // The endgame's state between checkpoints, and a checkpoint's verdict on the valuations.
  struct Endgame {
    bool have_previous = false;  // valuations from a checkpoint before
    bool have_est = false;       // a Cauchy estimate in est_prev
    bool have_candidate = false; // an ill-conditioned endpoint in `candidate`
    int attempts = 0;            // finishes tried
  };
  struct Verdict {
    bool finite_looking;  // every valuation above valuation_infinity
    bool infinite;        // a coordinate diverging at two checkpoints in a row
  };
  void begin_path(S t_start, S t_end, double first_step, bool start_noisy);
  Verdict checkpoint_verdict(double log_ratio, bool have_previous);
  bool finish(S t, S t_end, Endgame& e);
  bool cauchy_agrees(S t_end, S D, double rel, Endgame& e);
  Outcome after_failed_segment(PathCode seg, S t_end, const Endgame& e, PathCode& code);
  bool cauchy(S* v, S t_end, S D, double rel, S* out, int& c);
  bool valuations(S t, S t_end, double* out);
  bool plausible(const S* v, S t_end);
};

}  // namespace sixbar::homotopy
