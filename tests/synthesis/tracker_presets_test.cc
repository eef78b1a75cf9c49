// The synthesis trackers (synthesis/tracker_presets.h, and the tests' preimage tracker): each is valid, and each derived preset differs from
// the one it is derived from in the named part only.
#include "synthesis/tracker_presets.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/planted_preimage.h"
#include "synthesis/synthesize.h"

namespace sixbar::synthesis {
namespace {

TEST(TrackerPresets, EveryPresetIsValid) {
  for (const homotopy::TrackerOptions& o :
       {kFirstStretchTracker, kFirstRetryTracker, kFirstTightTracker, kFinalStretchTracker, kTaskSpaceFinalTracker,
        kTaskSpaceQuickTracker, kJumpTracker, kTaskSpaceJumpTracker, kPreimageTracker,
        retry_tracker(kFinalStretchTracker, 3000), cognate_tracker(kTaskSpaceFinalTracker, true)})
    EXPECT_NO_THROW(o.validate());
  EXPECT_NO_THROW(SynthesisOptions().validate());
}

TEST(TrackerPresets, DerivedPresetsChangeTheirNamedPart) {
  // The jump trackers: the final ones with conservative steps, each with its own tests for infinity.
  EXPECT_EQ(kJumpTracker.step.predictor_target, homotopy::kConservativeSteps.predictor_target);
  EXPECT_EQ(kJumpTracker.corrector.tolerance, kFinalStretchTracker.corrector.tolerance);
  EXPECT_EQ(kTaskSpaceJumpTracker.divergence.stop_norm, kTaskSpaceFinalTracker.divergence.stop_norm);
  EXPECT_EQ(kTaskSpaceJumpTracker.divergence.large_norm, kTaskSpaceFinalTracker.divergence.large_norm);
  EXPECT_EQ(kTaskSpaceJumpTracker.divergence.large_norm_steps, kJumpTracker.divergence.large_norm_steps);
  EXPECT_EQ(kTaskSpaceJumpTracker.step.max_steps, kJumpTracker.step.max_steps);
  // The quick tracker: the task-space final one with looser steps only.
  EXPECT_GT(kTaskSpaceQuickTracker.step.predictor_target, kTaskSpaceFinalTracker.step.predictor_target);
  EXPECT_EQ(kTaskSpaceQuickTracker.step.max_steps, kTaskSpaceFinalTracker.step.max_steps);
  EXPECT_EQ(kTaskSpaceQuickTracker.corrector.tolerance, kTaskSpaceFinalTracker.corrector.tolerance);
  // The preimage tracker has no stop norm and no stall test; the final one has both.
  EXPECT_TRUE(std::isinf(kPreimageTracker.divergence.stop_norm));
  EXPECT_EQ(kPreimageTracker.divergence.stall_ratio, 0);
  EXPECT_GT(kFinalStretchTracker.divergence.stall_ratio, 0);
  // The cognates from a task-space set go past the stop norm; from the complete set they do not.
  EXPECT_TRUE(std::isinf(cognate_tracker(kTaskSpaceFinalTracker, true).divergence.stop_norm));
  EXPECT_EQ(cognate_tracker(kFinalStretchTracker, false).divergence.stop_norm,
            kFinalStretchTracker.divergence.stop_norm);
}

TEST(TrackerPresets, SynthesisRefusesAnInvalidTracker) {
  SynthesisOptions options;
  for (homotopy::TrackerOptions* t : options.final_stretch_trackers()) t->corrector.tolerance = -1;
  EXPECT_THROW(options.validate(), std::invalid_argument);
  options = SynthesisOptions();
  options.final_stretch = 0;
  EXPECT_THROW(options.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace sixbar::synthesis
