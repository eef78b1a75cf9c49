#include "homotopy/tracker.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "homotopy/scalar.h"
#include "homotopy/tracker_core.h"
#include "homotopy/tracker_corrector.h"
#include "homotopy/tracker_divergence.h"
#include "homotopy/tracker_endgame.h"
#include "homotopy/tracker_predictor.h"
#include "homotopy/tracker_refinement.h"

namespace sixbar::homotopy {

using tracking::Outcome;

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
