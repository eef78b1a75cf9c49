#pragma once
// The path tracker (docs/equations.md §7): adaptive RK4 predictor, Newton corrector in a weighted (scaled) norm,
// step-size control from the corrector's first update, an endgame near t_end (valuation test for paths
// that diverge, Cauchy integral for singular endpoints), a second pass in double-double for paths that fail
// in double, and a final Newton refinement that reports residual and condition number for every endpoint.
#include <complex>
#include <memory>

#include "homotopy/homotopy.h"
#include "homotopy/path_result.h"
#include "homotopy/tracker_options.h"

namespace sixbar::homotopy {

class Tracker {
 public:
  // The homotopy must outlive the tracker. One Tracker per thread; it is reused for many paths and owns
  // all its workspace, so tracking allocates only the PathResult.
  explicit Tracker(const Homotopy& h, TrackerOptions options = {});
  // With `solver` for the double Jacobians instead of h.make_linear_solver() (a LaneGroup's lane).
  Tracker(const Homotopy& h, TrackerOptions options, std::unique_ptr<LinearSolver> solver);
  ~Tracker();
  Tracker(const Tracker&) = delete;
  Tracker& operator=(const Tracker&) = delete;

  // Tracks from (x_start, t_start) to t_end with endgame and refinement. The result does not depend on
  // which paths this tracker tracked before.
  PathResult track(const Complex* x_start, Complex t_start = 1.0, Complex t_end = 0.0);

  // Newton refinement of x at t, in double then (if needed) double-double; fills x, residual, condition
  // and code (success when it converged quadratically to a point with condition below max_condition,
  // singular otherwise).
  PathResult refine(const Complex* x, Complex t);

  // track() from (x, t_start) on, as the continuation of a path tracked elsewhere in double
  // (homotopy/lockstep_tracker.h): its next step `step` (in |t|) and whether its residuals were already in
  // double-double (TrackerOptions::corrector.residual_refinement_below) carry over; the step counts start afresh.
  PathResult resume(const Complex* x, Complex t_start, Complex t_end, double step, bool noisy);

  // What track() does once its tracking in double has failed with `code` at (x, t), after `steps`
  // accepted and `rejected` rejected steps: the double-double pass (from (x, t) with double_double_resume,
  // else from the start) where double_double_pass is set, then the endpoint's classification. For a
  // tracking in double done elsewhere (homotopy/lockstep_tracker.h).
  PathResult after_failure(const Complex* x, Complex t, PathCode code, int steps, int rejected,
                           const Complex* x_start, Complex t_start, Complex t_end);

  const TrackerOptions& options() const { return options_; }

 private:
  template <class S>
  struct Core;
  // track()'s conclusion from the double pass's outcome (tracking::Outcome in homotopy/tracker_core.h, as an int).
  PathResult conclude(int outcome, PathCode code, const Complex* x, Complex t_reached, int steps, int rejected,
                      int cycle, const Complex* x_start, Complex t_start, Complex t_end);
  const Homotopy& homotopy_;
  TrackerOptions options_;
  std::unique_ptr<Core<Complex>> core_;
  std::unique_ptr<Core<ComplexDD>> core_dd_;
};

}  // namespace sixbar::homotopy
