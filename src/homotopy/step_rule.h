#pragma once
// The step rule that Tracker (homotopy/tracker.h) and LockstepTracker (homotopy/lockstep_tracker.h) share,
// written once so that a lane follows Tracker's steps bitwise (docs/equations.md §7): the next step's
// fraction of the segment, and its growth or halving after the corrector's verdict. Each tracker applies
// it to its own scalars (Tracker: double and double-double along any segment; LockstepTracker: four real-t
// lanes in SIMD vectors), so the predictor and the corrector stay in each: the compiler contracts their
// arithmetic into FMAs by context, and a shared form changed Tracker's roundings (docs/homotopy.md).
#include <algorithm>
#include <cmath>

#include "homotopy/tracker_options.h"

namespace sixbar::homotopy::step_rule {

struct Proposal {
  double fraction;  // of the segment
  bool last;        // the step ends the segment
};

// At fraction s of a segment of length `length`, a step of `step` in |t| (at most `cap`): the rest of the
// segment when that is within 1e-12 of its end.
inline Proposal propose(double s, double step, double cap, double length) {
  double fraction = std::min(std::min(step, cap) / length, 1.0 - s);
  const bool last = s + fraction >= 1.0 - 1e-12;
  if (last) fraction = 1.0 - s;
  return {fraction, last};
}

// The next step after an accepted one of `taken` (in |t|) whose first Newton update was `first`: RK4's
// local error is O(h^5), so the first update is aimed at predictor_target, by a factor in [0.5, 2].
inline double after_acceptance(double taken, double first, const StepControl& c) {
  const double factor = first > 0 ? 0.9 * std::pow(c.predictor_target / first, 0.2) : 2.0;
  return taken * std::clamp(factor, 0.5, 2.0);
}

// The next step after a rejected one of `taken`.
inline double after_rejection(double taken) { return taken * 0.5; }

// A step below min_step (relative to the path's length) ends the path as step_too_small.
inline bool too_small(double step, double path_length, const StepControl& c) { return step < c.min_step * path_length; }

// A rejection with residuals in double-double (`noisy`), counted in noisy_rejected: true when the path
// has had more than max_noisy_rejections of them (it goes on in the double-double pass).
inline bool too_many_noisy_rejections(bool noisy, int& noisy_rejected, const CorrectorOptions& c) {
  return noisy && c.max_noisy_rejections > 0 && ++noisy_rejected > c.max_noisy_rejections;
}

}  // namespace sixbar::homotopy::step_rule
