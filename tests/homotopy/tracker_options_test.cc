// TrackerOptions: the presets are valid, validate() refuses contradictions by name, and neither a Tracker
// nor track_paths runs with options it refuses.
#include "homotopy/tracker_options.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "homotopy/solve.h"
#include "homotopy/total_degree.h"
#include "homotopy/tracker.h"
#include "test_systems.h"

namespace sixbar::homotopy {
namespace {

// The message validate() throws, or "" when it accepts.
std::string refusal(const TrackerOptions& o) {
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(TrackerOptions, PresetsAreValid) {
  EXPECT_EQ(refusal(kDefaultTracker), "");
  EXPECT_EQ(refusal(kConservativeTracker), "");
}

TEST(TrackerOptions, WithReplacesOnlyTheNamedPart) {
  const TrackerOptions o = kDefaultTracker.with(kConservativeSteps);
  EXPECT_EQ(o.step.predictor_target, kConservativeSteps.predictor_target);
  EXPECT_EQ(o.step.max_steps, kConservativeSteps.max_steps);
  EXPECT_NE(o.step.predictor_target, kDefaultTracker.step.predictor_target);
  EXPECT_EQ(o.corrector.tolerance, kDefaultTracker.corrector.tolerance);
  EXPECT_EQ(o.endgame.start, kDefaultTracker.endgame.start);
  EXPECT_EQ(o.precision.max_condition, kDefaultTracker.precision.max_condition);
}

TEST(TrackerOptions, RefusesContradictionsNamingTheSetting) {
  TrackerOptions aim_beyond_rejection = kDefaultTracker;
  aim_beyond_rejection.step.predictor_target = 2 * aim_beyond_rejection.step.max_first_correction;
  EXPECT_NE(refusal(aim_beyond_rejection).find("step.predictor_target"), std::string::npos);

  TrackerOptions resume_without_pass = kDefaultTracker;
  resume_without_pass.precision.double_double_pass = false;
  resume_without_pass.precision.double_double_resume = true;
  EXPECT_NE(refusal(resume_without_pass).find("precision.double_double_resume"), std::string::npos);

  TrackerOptions noisy_without_refinement = kDefaultTracker;
  noisy_without_refinement.corrector.max_noisy_rejections = 10;
  EXPECT_NE(refusal(noisy_without_refinement).find("corrector.max_noisy_rejections"), std::string::npos);

  TrackerOptions nan_tolerance = kDefaultTracker;
  nan_tolerance.corrector.tolerance = std::nan("");
  EXPECT_NE(refusal(nan_tolerance).find("corrector.tolerance"), std::string::npos);

  TrackerOptions endgame_below_its_floor = kDefaultTracker;
  endgame_below_its_floor.endgame.start = 0.5 * endgame_below_its_floor.endgame.min_radius;
  EXPECT_NE(refusal(endgame_below_its_floor).find("endgame.min_radius"), std::string::npos);

  TrackerOptions ratio_one = kDefaultTracker;
  ratio_one.divergence.test_ratio = 1;
  EXPECT_NE(refusal(ratio_one).find("divergence.test_ratio"), std::string::npos);
}

TEST(TrackerOptions, NeitherTrackerNorTrackPathsRunsWithRefusedOptions) {
  const testing::Katsura system(3);
  const TotalDegreeHomotopy h(system, {}, gamma_from_seed(1));
  TrackerOptions bad = kDefaultTracker;
  bad.step.max_steps = 0;
  EXPECT_THROW(Tracker(h, bad), std::invalid_argument);
  SolveOptions options;
  options.threads = 2;
  options.tracker = bad;
  bool tracked = false;
  EXPECT_THROW(track_paths(h, h.num_paths(), [&](std::size_t i, Complex* x) { h.start_solution(i, x); },
                           options, [&](const Endpoint&) { tracked = true; }),
               std::invalid_argument);
  EXPECT_FALSE(tracked);
}

}  // namespace
}  // namespace sixbar::homotopy
