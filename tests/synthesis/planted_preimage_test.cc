// synthesis::planted_preimage: the planted linkage's path at the generic parameters. Tracked forward by
// synthesize (a set of that one orbit), it returns the planted linkage; no monodromy is needed.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "support/planting.h"
#include "mechanism/symmetry.h"
#include "mechanism/synthesis_system.h"
#include "support/planted_preimage.h"
#include "synthesis/start_pair.h"
#include "synthesis/synthesize.h"
#include "test_support.h"
#include "support/planted_cases.h"

namespace sixbar::synthesis {
namespace {

using mechanism::joint_distance;

TEST(PlantedPreimage, SynthesisFromThePreimageReturnsThePlantedLinkage) {
  GenericSet generic;  // the parameters of a generic set (sixbar generic --seed 7), no orbits
  generic.parameters = random_start_pair(7).parameters;
  std::mt19937_64 rng(2024);
  const auto planted = mechanism::plant_task(rng);
  ASSERT_TRUE(planted.has_value());
  const mechanism::Parameters task = mechanism::task_parameters(planted->tasks);
  SynthesisOptions options;
  options.threads = 1;
  options.seed = 1;

  const PlantedPreimage p = planted_preimage(task, planted->linkage, generic, options.seed);
  ASSERT_TRUE(p.ok()) << homotopy::to_string(p.at_task.code) << ", " << homotopy::to_string(p.preimage.code);
  // At the task: a solution of the rounded task near the planted linkage; at the generic parameters: a
  // solution there, and not a physical one.
  EXPECT_GT(p.at_task.condition, 1e3);
  EXPECT_LT(joint_distance(p.linkage(), planted->linkage), 1e-3);
  mechanism::Unknowns at_task, pre;
  std::copy(p.at_task.x.begin(), p.at_task.x.end(), at_task.begin());
  std::copy(p.preimage.x.begin(), p.preimage.x.end(), pre.begin());
  EXPECT_LT(mechanism::relative_residual(at_task, task), 1e-12);
  mechanism::Parameters base;
  std::copy(generic.parameters.begin(), generic.parameters.end(), base.begin());
  EXPECT_LT(mechanism::relative_residual(pre, base), 1e-12);
  EXPECT_FALSE(mechanism::is_physical(pre, 1e-6));

  // Only the refinement: the same point at the task, bit for bit, and no path tracked.
  const PlantedPreimage only =
      planted_preimage(task, planted->linkage, generic, options.seed, /*track_preimage=*/false);
  EXPECT_EQ(only.at_task.x, p.at_task.x);
  EXPECT_TRUE(only.preimage.x.empty());
  EXPECT_FALSE(only.ok());

  // Forward along synthesize's arc (the same gamma) from the preimage alone: the planted linkage.
  GenericSet one = generic;
  one.representatives = p.preimage.x;
  const SynthesisResult result = synthesize(task, one, options);
  EXPECT_EQ(result.summary.paths, 1u);
  double best = 1e300;
  for (const auto& s : result.linkages) best = std::min(best, joint_distance(s.linkage, p.linkage()));
  EXPECT_LT(best, 1e-8) << result.summary.physical << " physical solutions";
  EXPECT_EQ(result.summary.duplicate_paths, 0u);

  // The same orbit stored twice (through another member): both paths end in one orbit, also when both
  // are retracked with the jump tracker, and the second is counted as a duplicate path, not as 6 more
  // solutions.
  GenericSet twice = one;
  std::vector<Complex> members(60);
  ASSERT_TRUE(mechanism::StephensonGroupAction().orbit(p.preimage.x.data(), members.data()));
  twice.representatives.insert(twice.representatives.end(), members.begin() + 30, members.begin() + 40);
  const SynthesisResult doubled = synthesize(task, twice, options);
  EXPECT_EQ(doubled.summary.paths, 2u);
  // The second path reaches a group image of the first one's point already in the first stretch, where
  // every member of an orbit is looked up: both are retracked there, with the retry tracker and then with
  // the tight one, and still share the orbit.
  EXPECT_EQ(doubled.summary.first_retracked, 4u);
  EXPECT_EQ(doubled.summary.first_colliding, 2u);
  EXPECT_EQ(result.summary.first_retracked, 0u);
  EXPECT_EQ(result.summary.first_colliding, 0u);
  EXPECT_EQ(doubled.summary.duplicate_paths, 1u);
  EXPECT_EQ(doubled.summary.jump_retracked, 2u);
  // The arrival is recorded: the second path, at the first one's point (one orbit: the same point up to
  // the group maps' round-off).
  ASSERT_EQ(doubled.duplicates.size(), 1u);
  EXPECT_EQ(doubled.duplicates[0].path, 1u);
  EXPECT_EQ(doubled.duplicates[0].other_path, 0u);
  EXPECT_LT(doubled.duplicates[0].distance, 1e-9);
  EXPECT_GT(doubled.duplicates[0].condition, 1.0);  // a nonsingular endpoint's condition
  EXPECT_LT(doubled.duplicates[0].condition, options.final_tracker.precision.max_condition);
  EXPECT_TRUE(result.duplicates.empty());
  EXPECT_EQ(result.summary.jump_retracked, 0u);
  EXPECT_EQ(doubled.summary.finite_nonsingular, result.summary.finite_nonsingular);
  EXPECT_EQ(doubled.summary.physical, result.summary.physical);
}

// For a linkage planted in double at a badly conditioned task, the exact solution of the task as written
// lies beyond the few Newton iterations of a refinement: cases 8 and 37 of the bench's hard cases, whose
// synthesized solution was 1.8e-4 and 6.3e-5 from the planted linkage, reach a root that far away, and
// one of condition near 1e13 that Newton in double-double confirms.
TEST(PlantedPreimage, ReachesTheRootOfTheTaskAsWrittenWhereItIsFarFromThePlantedLinkage) {
  GenericSet generic;
  generic.parameters = random_start_pair(7).parameters;
  for (const int number : {8, 37}) {
    const mechanism::PlantedCase c = testing::hard_case(number);
    const PlantedPreimage p = planted_preimage(mechanism::task_parameters(c.tasks), c.linkage, generic, 1, false);
    ASSERT_TRUE(homotopy::is_success(p.at_task.code)) << "case " << number;
    EXPECT_GT(p.at_task.condition, 1e12) << "case " << number;
    const double moved = joint_distance(p.linkage(), c.linkage);
    EXPECT_GT(moved, 1e-5) << "case " << number;
    EXPECT_LT(moved, 1e-3) << "case " << number;
  }
}

}  // namespace
}  // namespace sixbar::synthesis
