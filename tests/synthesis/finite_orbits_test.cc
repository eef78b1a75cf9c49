// FiniteOrbits and the planted solutions of badly conditioned tasks: the bench's hard planted cases
// (bench/synthesis/cases/hard-conditioned-40.jsonl) whose exact solutions have conditions above 1e14.
// Newton in double-double converges at them, so they are nonsingular solutions: refined they are a
// success, and an orbit stored through any of its members lists them among the physical linkages.
#include "synthesis/finite_orbits.h"

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "homotopy/parameter_homotopy.h"
#include "mechanism/symmetry.h"
#include "support/planted_preimage.h"
#include "synthesis/start_pair.h"
#include "test_support.h"
#include "support/planted_cases.h"

namespace sixbar::synthesis {
namespace {

using homotopy::Complex;

using mechanism::joint_distance;

TEST(FiniteOrbits, KeepsPhysicalSolutionsOfCondition1e14To1e15InEveryMemberOfTheirOrbit) {
  GenericSet generic;  // the route's parameters only
  generic.parameters = random_start_pair(7).parameters;
  const SynthesisOptions options;
  const mechanism::SynthesisSystem system;
  for (const int number : {23, 30, 35}) {
    const mechanism::PlantedCase c = testing::hard_case(number);
    const mechanism::Parameters task = mechanism::task_parameters(c.tasks);
    const PlantedPreimage planted = planted_preimage(task, c.linkage, generic, 1, false);
    // The task's exact solution: nonsingular (Newton converges in double-double) at condition > 1e14.
    ASSERT_TRUE(homotopy::is_success(planted.at_task.code)) << "case " << number;
    EXPECT_GT(planted.at_task.condition, 1e14) << "case " << number;
    EXPECT_LT(planted.at_task.condition, options.task_space_final_tracker.precision.max_condition);
    const mechanism::Linkage exact = planted.linkage();
    // Each member of its orbit, refined at the task, stands for the orbit: the exact solution is listed.
    const std::vector<Complex> p(task.begin(), task.end());
    const homotopy::ParameterHomotopy at_task(system, p, p, Complex(1.0));
    homotopy::Tracker refiner(at_task, options.task_space_final_tracker);
    mechanism::Unknowns x;
    std::copy_n(planted.at_task.x.begin(), mechanism::kNumUnknowns, x.begin());
    int member = 0;
    for (const mechanism::Unknowns& m : mechanism::orbit(x)) {
      const homotopy::PathResult arrival = refiner.refine(m.data(), 0.0);
      ASSERT_TRUE(homotopy::is_success(arrival.code)) << "case " << number << ", member " << member;
      FiniteOrbits orbits(task, at_task, options.task_space_final_tracker, options);
      EXPECT_TRUE(orbits.store(arrival, 0).inserted);
      SynthesisResult result;
      orbits.move_into(result);
      double nearest = 1e300;
      for (const PhysicalSolution& s : result.linkages) nearest = std::min(nearest, joint_distance(s.linkage, exact));
      EXPECT_LT(nearest, 1e-9) << "case " << number << ", stored through member " << member;
      ++member;
    }
  }
}

}  // namespace
}  // namespace sixbar::synthesis
