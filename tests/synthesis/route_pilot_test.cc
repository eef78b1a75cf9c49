// synthesis::pilot_route: the route's gamma chosen by tracking a sample of the set's paths along each
// candidate. Small sets: the tests ask for samples the default (16 paths at least) would not take.
#include "synthesis/route_pilot.h"

#include <algorithm>
#include <optional>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "support/planting.h"
#include "mechanism/task_positions.h"
#include "support/planted_preimage.h"
#include "test_support.h"

namespace sixbar::synthesis {
namespace {

using testing::small_task_space_set;

// The first planted task of the bench's draws (value() throws, failing the test, should none be drawn).
mechanism::PlantedTask first_planted_task() {
  std::mt19937_64 rng(2024);
  return mechanism::plant_task(rng).value();
}

TEST(RoutePilot, CandidateZeroIsTheSeedAndTheOthersDiffer) {
  std::set<std::uint64_t> seeds;
  for (int k = 0; k < 8; ++k) seeds.insert(route_candidate_seed(5, k));
  EXPECT_EQ(route_candidate_seed(5, 0), 5u);
  EXPECT_EQ(seeds.size(), 8u);
}

// The pilot keeps the candidate whose sample took the fewest steps, synthesis tracks along it (the same
// result as asking for that seed alone), and a planted linkage whose preimage was tracked along it is found.
TEST(RoutePilot, SynthesisFollowsTheCandidateOfFewestSteps) {
  const GenericSet set = small_task_space_set(30);  // 12-20 orbits
  const mechanism::PlantedTask planted = first_planted_task();
  const mechanism::Parameters task = mechanism::task_parameters(planted.tasks);
  SynthesisOptions options;
  options.threads = 2;
  options.route_candidates = 4;
  options.pilot_paths = 6;
  options.pilot_share = 1;

  ASSERT_GE(set.orbits(), 6u);
  // A seed whose own gamma is not the cheapest, so that following the pilot is seen.
  RoutePilot pilot;
  for (options.seed = 3; options.seed < 12; ++options.seed) {
    pilot = pilot_route(task, set, options);
    if (pilot.candidate != 0) break;
  }
  ASSERT_NE(pilot.candidate, 0) << "seeds 3 to 11 all kept their own gamma";
  ASSERT_EQ(pilot.steps.size(), 4u);
  EXPECT_EQ(pilot.paths, 6u);
  const auto fewest = std::min_element(pilot.steps.begin(), pilot.steps.end()) - pilot.steps.begin();
  EXPECT_EQ(pilot.candidate, fewest);
  EXPECT_EQ(pilot.seed, route_candidate_seed(options.seed, pilot.candidate));
  // Every candidate tracked the sample over both stretches: at least a step a path and stretch.
  for (std::size_t steps : pilot.steps) EXPECT_GE(steps, 2 * pilot.paths);
  // Distinct gammas trace distinct arcs: the sample's cost is not the same along all of them.
  EXPECT_GT(*std::max_element(pilot.steps.begin(), pilot.steps.end()), pilot.steps[static_cast<std::size_t>(fewest)]);

  const SynthesisResult chosen = synthesize(task, set, options);
  EXPECT_EQ(chosen.summary.route_seed, pilot.seed);
  EXPECT_EQ(chosen.summary.route_candidate, pilot.candidate);
  SynthesisOptions alone = options;
  alone.seed = pilot.seed;
  alone.route_candidates = 1;
  const SynthesisResult repeated = synthesize(task, set, alone);
  EXPECT_EQ(repeated.summary.route_seed, pilot.seed);
  EXPECT_EQ(repeated.summary.seconds_pilot, 0.0);
  EXPECT_EQ(repeated.summary.finite_nonsingular, chosen.summary.finite_nonsingular);
  EXPECT_EQ(repeated.summary.physical, chosen.summary.physical);
  EXPECT_EQ(repeated.summary.at_infinity + repeated.summary.singular + repeated.summary.failed,
            chosen.summary.at_infinity + chosen.summary.singular + chosen.summary.failed);

  const PlantedPreimage path = planted_preimage(task, planted.linkage, set, pilot.seed);
  ASSERT_TRUE(path.ok());
  const SynthesisResult result = synthesize(task, testing::with_preimage(set, path), alone);
  EXPECT_LT(testing::nearest_linkage(result, path.linkage()), 1e-8) << "condition " << path.at_task.condition;
}

// One candidate, or a sample below 16 paths (the default share of a small set): no pilot, the seed's gamma.
TEST(RoutePilot, NoPilotForOneCandidateOrASmallSample) {
  const GenericSet set = small_task_space_set(4);
  const mechanism::PlantedTask planted = first_planted_task();
  const mechanism::Parameters task = mechanism::task_parameters(planted.tasks);
  SynthesisOptions options;
  options.threads = 2;
  options.seed = 11;
  const RoutePilot by_default = pilot_route(task, set, options);  // a 64th of a few orbits: no sample
  EXPECT_EQ(by_default.paths, 0u);
  EXPECT_EQ(by_default.seed, 11u);
  EXPECT_TRUE(by_default.steps.empty());
  options.pilot_share = 1;
  options.route_candidates = 1;
  const RoutePilot one = pilot_route(task, set, options);
  EXPECT_EQ(one.paths, 0u);
  EXPECT_EQ(one.seed, 11u);
}

}  // namespace
}  // namespace sixbar::synthesis
