// synthesis::choose_best_conditioned_cognates and condition_number: the middle point of a planted orbit's
// path replaced by its cognate of smallest condition number, and that number as the tracker measures it.
#include "synthesis/cognate_choice.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "homotopy/parameter_homotopy.h"
#include "homotopy/tracker.h"
#include "support/planting.h"
#include "mechanism/symmetry.h"
#include "support/planted_preimage.h"
#include "synthesis/route.h"
#include "synthesis/synthesize.h"
#include "synthesis/tracking_space.h"
#include "test_support.h"

namespace sixbar::synthesis {
namespace {

TEST(CognateChoice, PicksTheCognateOfSmallestConditionNumber) {
  const GenericSet set = testing::small_generic_set(5);
  std::mt19937_64 rng(2024);
  const mechanism::PlantedTask planted = mechanism::plant_task(rng).value();
  const mechanism::Parameters task = mechanism::task_parameters(planted.tasks);
  const Route route = synthesis_route(set, task, homotopy::gamma_from_seed(3), SynthesisOptions().final_stretch);
  const TrackingSpace space(set);
  const homotopy::ParameterHomotopy final_stretch(space.system(), route.final_stretch.from, route.final_stretch.to,
                                                  route.final_stretch.gamma);
  // The set's orbits carried to the middle point, each in all three cognates.
  const homotopy::ParameterHomotopy first(space.system(), route.first_stretch.from, route.first_stretch.to,
                                          route.first_stretch.gamma);
  homotopy::Tracker tracker(first, kFirstTightTracker);
  homotopy::Tracker refine(final_stretch, kFinalStretchTracker);
  const mechanism::StephensonGroupAction group;
  std::vector<Complex> points;
  std::vector<std::size_t> which;
  std::vector<std::vector<Complex>> triples;
  for (std::size_t i = 0; i < set.orbits(); ++i) {
    const homotopy::PathResult r = tracker.track(set.representatives.data() + 10 * i);
    ASSERT_TRUE(homotopy::is_success(r.code));
    std::vector<Complex> orbit(60);
    ASSERT_TRUE(group.orbit(r.x.data(), orbit.data()));
    for (int k = 0; k < 3; ++k) {
      // The condition number as the tracker's refinement measures it at a solution.
      const homotopy::PathResult m = refine.refine(orbit.data() + 10 * k, 1.0);
      EXPECT_NEAR(condition_number(final_stretch, orbit.data() + 10 * k, 1.0), m.condition, 1e-6 * m.condition);
      which.push_back(points.size() / 10);
      points.insert(points.end(), orbit.begin() + 10 * k, orbit.begin() + 10 * k + 10);
    }
    triples.push_back(orbit);
  }
  // Copies of the 15 points, enough that the work is split over three threads (a few hundred points a
  // thread, cognate_choice.cc); one thread on the same points must give the same bits.
  const std::size_t copies = 60, per_copy = points.size() / 10;
  for (std::size_t c = 1; c < copies; ++c) {
    points.insert(points.end(), points.begin(), points.begin() + static_cast<std::ptrdiff_t>(10 * per_copy));
    for (std::size_t k = 0; k < per_copy; ++k) which.push_back(c * per_copy + which[k]);
  }
  ASSERT_GE(which.size(), 2 * 256u);
  const std::vector<Complex> before = points;
  std::vector<Complex> one_thread = points;
  choose_best_conditioned_cognates(final_stretch, 1.0, points, which, 3);
  choose_best_conditioned_cognates(final_stretch, 1.0, one_thread, which, 1);
  EXPECT_TRUE(points == one_thread) << "the threads' results differ from one thread's";
  std::size_t moved = 0;
  for (std::size_t c = 0; c < copies; ++c) {
    for (std::size_t i = 0; i < triples.size(); ++i) {
      double best = 1e300;
      for (int k = 0; k < 3; ++k)
        best = std::min(best, condition_number(final_stretch, triples[i].data() + 10 * k, 1.0));
      // Every member of the triple is replaced by the same, best conditioned, cognate.
      for (int k = 0; k < 3; ++k) {
        const std::size_t at = 10 * (c * per_copy + 3 * i + static_cast<std::size_t>(k));
        const Complex* x = points.data() + at;
        // (each member's own maps give the cognate to the last bits only)
        EXPECT_NEAR(condition_number(final_stretch, x, 1.0), best, 1e-6 * best)
            << "copy " << c << " orbit " << i << " member " << k;
        moved += !std::equal(x, x + 10, before.data() + at);
      }
    }
  }
  EXPECT_GE(moved, copies * 2 * triples.size());  // at least the two members of each triple that were not the best
}

}  // namespace
}  // namespace sixbar::synthesis
