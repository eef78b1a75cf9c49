// The task-space set: derived from a (small) generic set, on the task space, solving the system there,
// reaching planted linkages, and refusing what it cannot reach.
#include "synthesis/task_space_set.h"

#include <algorithm>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <unistd.h>

#include <gtest/gtest.h>

#include "homotopy/solution_store.h"
#include "synthesis/verify_generic_set.h"
#include "support/planting.h"
#include "mechanism/task_positions.h"
#include "mechanism/task_space_system.h"
#include "support/planted_preimage.h"
#include "synthesis/task_space_start.h"
#include "test_support.h"

namespace sixbar::synthesis {
namespace {

using testing::as_parameters;
using testing::small_generic_set;



TEST(TaskSpaceSet, DerivedSetSolvesTheSystemOnTheTaskSpace) {
  const GenericSet full = small_generic_set(24);
  TaskSpaceSetOptions options;
  options.threads = 2;
  const GenericSet set = derive_task_space_set(full, options);
  EXPECT_TRUE(set.task_space);
  EXPECT_TRUE(mechanism::on_task_space(set.parameters, 1e-15));
  // About 42% of the complete set's orbits stay finite on the task space; a sample of 24 keeps some and
  // loses some.
  EXPECT_GT(set.orbits(), 0u);
  EXPECT_LT(set.orbits(), full.orbits());
  ASSERT_TRUE(set.statistics.derivation.has_value());
  EXPECT_EQ(set.statistics.derivation->paths, full.orbits());
  EXPECT_EQ(set.statistics.derivation->finite_nonsingular, set.solutions());
  const mechanism::Parameters p = as_parameters(set.parameters);
  for (std::size_t i = 0; i < set.orbits(); ++i) {
    mechanism::Unknowns x;
    std::copy_n(&set.representatives[10 * i], 10, x.begin());
    EXPECT_LT(mechanism::relative_residual(x, p), 1e-10) << "orbit " << i;
  }
  // The file keeps the kind; a set of the other kind cannot be derived again.
  const auto path = std::filesystem::temp_directory_path() / ("sixbar-task-space-" + std::to_string(::getpid()) + ".sxs");
  save_generic_set(path, set);
  const GenericSet back = load_generic_set(path);
  std::filesystem::remove(path);
  EXPECT_TRUE(back.task_space);
  EXPECT_EQ(back.representatives, set.representatives);
  EXPECT_THROW(derive_task_space_set(back, options), std::invalid_argument);
  EXPECT_FALSE(full.task_space);
  // A derived set some of whose paths did not end clean is "incomplete", and is read back as such.
  GenericSet partial = set;
  partial.status = GenericSetStatus::kIncomplete;
  save_generic_set(path, partial);
  const GenericSet partial_back = load_generic_set(path);
  std::filesystem::remove(path);
  EXPECT_EQ(partial_back.status, GenericSetStatus::kIncomplete);
}

// Closing under monodromy keeps every orbit and adds only solutions at the set's point. A set derived
// from 10 orbits is a small part of the 253,637, so loops within the task space find new ones at once;
// the budget stops the run.
TEST(TaskSpaceSet, ClosingKeepsEveryOrbitAndAddsSolutions) {
  TaskSpaceSetOptions derive;
  derive.threads = 2;
  const GenericSet set = derive_task_space_set(small_generic_set(10), derive);
  GenericSetOptions close;
  close.threads = 2;
  close.budget_seconds = 3.0;  // room for new orbits beside other work
  const GenericSet closed = close_task_space_set(set, close);
  EXPECT_TRUE(closed.task_space);
  EXPECT_EQ(closed.parameters, set.parameters);
  ASSERT_GE(closed.orbits(), set.orbits());
  EXPECT_GT(closed.orbits(), set.orbits()) << "no loop found a new orbit in the budget";
  // Every orbit solves the system by verify's standard (relative residual at most 1e-6, or an exact
  // solution rounded to double): of a few thousand orbits some representatives read 1e-8..1e-7.
  VerifyOptions verify;
  verify.conditions = false;
  EXPECT_EQ(verify_generic_set(closed, verify).residuals_above_tolerance, 0u);
  homotopy::SolutionStore kept(10, 1e-9);  // the set's own orbits are kept (refined at the base point)
  for (std::size_t i = 0; i < closed.orbits(); ++i) kept.insert(&closed.representatives[10 * i]);
  for (std::size_t i = 0; i < set.orbits(); ++i)
    EXPECT_NE(kept.find(&set.representatives[10 * i]), homotopy::SolutionStore::npos) << "orbit " << i << " lost";
  ASSERT_TRUE(closed.statistics.closing.has_value());
  EXPECT_EQ(closed.statistics.closing->orbits_before, set.orbits());
  EXPECT_THROW(close_task_space_set(small_generic_set(2), close), std::invalid_argument);
}

// A start pair of the task space: x solves the system at its point w, which lies on the task space exactly
// (e = 0), and the seed decides both.
TEST(TaskSpaceSet, StartPairSolvesTheSystemOnTheTaskSpace) {
  for (std::uint64_t seed : {1u, 2u, 3u, 99u}) {
    const StartPair pair = random_task_space_start_pair(seed);
    ASSERT_EQ(pair.x.size(), 10u);
    ASSERT_EQ(pair.parameters.size(), static_cast<std::size_t>(mechanism::kNumParameters));
    for (int k = mechanism::kTaskSpaceDimension; k < mechanism::kNumParameters; ++k)
      EXPECT_EQ(pair.parameters[static_cast<std::size_t>(k)], Complex(0.0)) << k;
    mechanism::Unknowns x;
    std::copy_n(pair.x.begin(), 10, x.begin());
    const mechanism::Parameters p = as_parameters(mechanism::from_task_space_coordinates(pair.parameters));
    EXPECT_LT(mechanism::relative_residual(x, p), 1e-10) << "seed " << seed;
    const StartPair again = random_task_space_start_pair(seed);
    EXPECT_EQ(again.x, pair.x);
    EXPECT_EQ(again.parameters, pair.parameters);
  }
  EXPECT_NE(random_task_space_start_pair(1).parameters, random_task_space_start_pair(2).parameters);
}

// The direct set sits at the derived set's base point for the same seed, and holds solutions there, in
// distinct orbits, without any complete set.
TEST(TaskSpaceSet, DirectSetIsAtTheDerivedBasePointAndSolvesTheSystem) {
  GenericSetOptions options;
  options.threads = 2;
  options.seed = 5;
  options.target_orbits = 30;
  const GenericSet direct = compute_task_space_set(options);
  TaskSpaceSetOptions derive;
  derive.threads = 2;
  derive.seed = 5;
  EXPECT_EQ(direct.parameters, derive_task_space_set(small_generic_set(2), derive).parameters);
  EXPECT_TRUE(direct.task_space);
  // Its Q_j are those of equally spaced task positions, its S_j off the unit circle (not a real task).
  const mechanism::TaskPositions equal = mechanism::task_positions_from_function([](double) { return 0.0; });
  const mechanism::Parameters real = mechanism::task_parameters(equal);
  for (int j = 1; j <= mechanism::kPositions; ++j) {
    EXPECT_LT(std::abs(direct.parameters[mechanism::index_Q(j)] - real[mechanism::index_Q(j)]), 1e-15) << j;
    EXPECT_GT(std::abs(std::abs(direct.parameters[mechanism::index_S(j)]) - 1.0), 1e-6) << j;
  }
  EXPECT_TRUE(at_equally_spaced_base(direct));
  GenericSet former = direct;  // a set cached before: its Q_j random
  former.parameters = mechanism::embed_task_space(random_task_space_point(5).data());
  EXPECT_FALSE(at_equally_spaced_base(former));
  former.task_space = false;
  EXPECT_FALSE(at_equally_spaced_base(former));
  ASSERT_GE(direct.orbits(), 30u);
  const mechanism::Parameters p = as_parameters(direct.parameters);
  const mechanism::StephensonGroupAction group;
  homotopy::SolutionStore members(10, 1e-7);
  std::vector<Complex> orbit(60);
  for (std::size_t i = 0; i < direct.orbits(); ++i) {
    mechanism::Unknowns x;
    std::copy_n(&direct.representatives[10 * i], 10, x.begin());
    EXPECT_LT(mechanism::relative_residual(x, p), 1e-8) << "orbit " << i;
    ASSERT_TRUE(group.orbit(x.data(), orbit.data()));
    for (int k = 0; k < 6; ++k) EXPECT_TRUE(members.insert(orbit.data() + 10 * k).second) << "orbit " << i << " twice";
  }
}

// Synthesis from a task-space set tracks within the task space and ends at the task itself: the planted
// linkage (its preimage added, as the set is small) is among the physical solutions, exactly as refined at
// the task (conj(Q) in double differs from 1/Q in the last bit, which at condition 1e12 would move the
// endpoint by 1e-5 and make it non-physical: mechanism/task_space_system.h).
TEST(TaskSpaceSet, SynthesisFindsPlantedLinkagesAndRefusesComplexTasks) {
  TaskSpaceSetOptions derive;
  derive.threads = 2;
  const GenericSet set = derive_task_space_set(small_generic_set(10), derive);
  std::mt19937_64 rng(2024);
  for (int c = 0; c < 2; ++c) {
    auto planted = mechanism::plant_task(rng);
    ASSERT_TRUE(planted.has_value());
    const mechanism::Parameters task = mechanism::task_parameters(planted->tasks);
    SynthesisOptions options;
    options.threads = 2;
    options.seed = static_cast<std::uint64_t>(c + 1);
    const PlantedPreimage path = planted_preimage(task, planted->linkage, set, options.seed);
    ASSERT_TRUE(path.ok()) << "case " << c;
    const GenericSet with_planted = testing::with_preimage(set, path);
    const SynthesisResult result = synthesize(task, with_planted, options);
    EXPECT_EQ(result.summary.paths, with_planted.orbits());
    EXPECT_LT(testing::nearest_linkage(result, path.linkage()), 1e-8)
        << "case " << c << " (condition " << path.at_task.condition << ")";
    EXPECT_EQ(result.summary.physical % 2, 0u);
    // A complex task, off the task space, is refused rather than tracked to a subset of its solutions.
    mechanism::Parameters complex_task = task;
    complex_task[mechanism::index_Qb(3)] *= Complex(1.0, 0.01);
    EXPECT_THROW(synthesize(complex_task, set, options), std::invalid_argument);
  }
}

}  // namespace
}  // namespace sixbar::synthesis
