#pragma once
// The trackers of synthesis (synthesis/synthesize.h), as named presets derived from the homotopy's
// (homotopy/tracker_options.h) by changing named parts. The path is tracked in two stretches of one gamma
// arc (synthesis/route.h): to a generic point near the task with loose step control, where every endpoint
// is nonsingular and a jump shows as a duplicate, then the final stretch into the task with no endgame:
// the physical solutions of a real task are badly conditioned (condition 1e8 to 1e12), and a Cauchy
// endgame circling t = 0 there mixes nearby paths; tracking straight in, then double-double refinement,
// keeps them (docs/benchmarks.md).
#include <limits>

#include "homotopy/tracker_options.h"

namespace sixbar::synthesis {

namespace presets_detail {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace presets_detail

// Final-stretch steps: the loosest target that lost nothing on planted tasks (docs/benchmarks.md), and a
// budget for the paths to badly conditioned physical solutions, which need thousands of steps.
inline constexpr homotopy::StepControl kCarefulSteps{
    .max_steps = 10000, .predictor_target = 1e-5, .max_first_correction = 1e-3};

// The tests for infinity near a real task from the complete set: late and cautious enough that finite
// endpoints at |x| ~ 1e2 that grow for a decade are not lost; past |x| = 100 a path gets 3000 more steps
// (the rare finite endpoints at |x| ~ 1e3 need ~2300), and paths that crawl on a power law |x| ~ |t|^-1
// are ended by the stall test, which no finite endpoint trips (docs/benchmarks.md).
inline constexpr homotopy::DivergenceTests kNearTaskDivergence{.stop_norm = 1e4, .test_norm = 100, .test_samples = 3,
                                                               .large_norm = 100, .large_norm_steps = 3000,
                                                               .stall_ratio = 0.5, .stall_window = 200};
// From a task-space set nearly every path ends finite, some far out: the tests start at |x| = 1e6.
inline constexpr homotopy::DivergenceTests kTaskSpaceDivergence = [] {
  homotopy::DivergenceTests d = kNearTaskDivergence;
  d.stop_norm = 1e8;
  d.test_norm = 1e6;
  d.large_norm = 1e6;
  return d;
}();

// Generic parameters to a generic point of the arc, as loose as monodromy's tracking
// (GenericSetOptions::monodromy_tracker_options): every endpoint there is nonsingular, so a jump shows as a
// duplicate and is retracked, and each is kept straight whatever its condition (refinement checks it).
// Near a real task Newton updates in double stall at the round-off of the degree-8 terms, above the
// corrector's tolerance: they are accepted there rather than shrink the step to nothing (docs/benchmarks.md).
inline constexpr homotopy::TrackerOptions kFirstStretchTracker = [] {
  homotopy::TrackerOptions o = homotopy::kDefaultTracker;
  o.step.predictor_target = 3e-3;
  o.step.max_first_correction = 0.1;
  o.corrector.tolerance = 1e-6;
  o.corrector.accept_noise_below = 1e-7;
  o.endgame.start = 1e-6;
  o.endgame.finish_condition = presets_detail::kInfinity;
  o.precision.double_double_resume = true;
  return o;
}();
// First-stretch failures and duplicates, retracked round by round: the defaults.
inline constexpr homotopy::TrackerOptions kFirstRetryTracker = homotopy::kDefaultTracker;
// First-stretch paths that the retry tracker too ended in one orbit, or failed on.
inline constexpr homotopy::TrackerOptions kFirstTightTracker = homotopy::kConservativeTracker;

// The final stretch from the complete set, no endgame (endgame.start 1e-12): an endpoint tracked straight
// to the task is kept whatever its condition, for refinement to classify (a real task's finite endpoints,
// condition 1e6..1e12, would otherwise all go on to Cauchy loops). Round-off near the task is met by
// residuals in double-double; paths that stop short are retried from there in double-double (synthesize).
inline constexpr homotopy::TrackerOptions kFinalStretchTracker = [] {
  homotopy::TrackerOptions o = homotopy::kDefaultTracker.with(kCarefulSteps).with(kNearTaskDivergence);
  o.corrector.residual_refinement_below = 1e-6;
  o.endgame.start = 1e-12;
  o.endgame.finish_condition = presets_detail::kInfinity;
  o.precision.double_double_pass = false;
  // Exact solutions of real tasks reach condition 6e14 and Newton in double-double converges at them
  // (bench/synthesis/cases/hard-conditioned-40.jsonl, cases 23, 30, 35); a singular Jacobian reads 1e16 and
  // more in double, and that Newton decides anyway (Tracker::refine).
  o.precision.max_condition = 1e15;
  return o;
}();
// The final stretch from a task-space set: its tests for infinity, and the loosest corrector that kept the
// planted linkages. A path whose chord iteration keeps failing on a noisy double Jacobian ends finite
// only in the double-double retry: it is sent there after 100 such rejections instead of crawling.
inline constexpr homotopy::TrackerOptions kTaskSpaceFinalTracker = [] {
  homotopy::TrackerOptions o = kFinalStretchTracker.with(kTaskSpaceDivergence);
  o.corrector.tolerance = 1e-7;
  o.corrector.max_noisy_rejections = 100;
  return o;
}();
// The quick first pass over the final stretch from a task-space set, steps aimed 30 times looser. Nothing
// it does not end finite is lost: such a path is tracked again with kTaskSpaceFinalTracker, and a jump onto
// a finite track ends on another path's point, a duplicate that the jump pass retracks.
inline constexpr homotopy::TrackerOptions kTaskSpaceQuickTracker = [] {
  homotopy::StepControl quick = kCarefulSteps;
  quick.predictor_target = 3e-4;
  quick.max_first_correction = 3e-2;
  return kTaskSpaceFinalTracker.with(quick);
}();
// Both paths of every duplicate, over the final stretch once more: conservative steps (about 2.5 times
// the careful ones) with a large-norm budget to match, in double-double where double fails.
inline constexpr homotopy::TrackerOptions kJumpTracker = [] {
  homotopy::TrackerOptions o = kFinalStretchTracker.with(homotopy::kConservativeSteps);
  o.divergence.large_norm_steps = 8000;
  o.precision.double_double_pass = true;
  return o;
}();
// The same from a task-space set: it tells finite from infinite as kTaskSpaceFinalTracker does.
inline constexpr homotopy::TrackerOptions kTaskSpaceJumpTracker = [] {
  homotopy::DivergenceTests d = kTaskSpaceDivergence;
  d.large_norm_steps = kJumpTracker.divergence.large_norm_steps;
  return kJumpTracker.with(d);
}();
// A final-stretch tracker for paths retried from where they stopped: its double-double pass, resumed
// there, with `max_steps` a pass.
constexpr homotopy::TrackerOptions retry_tracker(homotopy::TrackerOptions final_tracker, int max_steps) {
  final_tracker.precision.double_double_pass = true;
  final_tracker.precision.double_double_resume = true;
  final_tracker.step.max_steps = max_steps;
  return final_tracker;
}

// The paths still unresolved after the cognates, once more from the middle point (lost_retrack): the jump
// tracker's conservative steps, in double alone and at most 4000 steps a path (the retry and the cognates
// had double-double; the paths it rescued at planted case 17 took 1500 to 2000 steps, and a path into a
// truly singular point would crawl on).
constexpr homotopy::TrackerOptions lost_tracker(homotopy::TrackerOptions jump_tracker) {
  jump_tracker.precision.double_double_pass = false;
  jump_tracker.step.max_steps = 4000;
  return jump_tracker;
}

// The cognates of an unresolved path tracked from the middle point (synthesis/cognate_rescue.h): the
// final-stretch tracker with its double-double pass, resumed where double stopped. From a task-space set
// without the stop norm: a path at infinity there may have passed it in mid-arc, in every member of its
// orbit, and come back to a finite endpoint; the other tests for infinity end the cognates that diverge.
constexpr homotopy::TrackerOptions cognate_tracker(homotopy::TrackerOptions final_tracker, bool task_space) {
  final_tracker.precision.double_double_pass = true;
  final_tracker.precision.double_double_resume = true;
  if (task_space) final_tracker.divergence.stop_norm = presets_detail::kInfinity;
  return final_tracker;
}

}  // namespace sixbar::synthesis
