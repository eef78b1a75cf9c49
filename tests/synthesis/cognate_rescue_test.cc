// synthesis::rescue_by_cognates, and synthesis through it: a planted linkage whose tracked member of the
// orbit ends singular is found through a cognate. The members of a planted orbit differ in condition at
// their task, so a max_condition between them makes one member singular and leaves another nonsingular,
// as rounding and degenerate limits do at real tasks (synthesis/cognate_rescue.h).
#include "synthesis/cognate_rescue.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "homotopy/parameter_homotopy.h"
#include "homotopy/tracker.h"
#include "support/planting.h"
#include "mechanism/symmetry.h"
#include "support/planted_preimage.h"
#include "synthesis/route.h"
#include "synthesis/tracking_space.h"
#include "test_support.h"

namespace sixbar::synthesis {
namespace {

using testing::small_generic_set;

// A planted task, its exact solution's orbit there, and the final stretch of one route to it.
struct PlantedOrbit {
  GenericSet set;
  mechanism::Parameters task{};
  mechanism::Linkage linkage;                      // the exact solution of the rounded task
  homotopy::PathResult preimage;                   // of member 0, at the set's parameters
  std::vector<Complex> members;                    // at the task, 6 x 10
  std::vector<double> condition;                   // of each member at the task
  std::size_t worst = 0, best = 0;                 // members of the largest and smallest condition
};

constexpr std::uint64_t kSeed = 3;

// The fifth of the bench's draws: its cognates' conditions at the task are 1.4e11, 1.1e12 and 1.2e12
// (the first draw's lie within a factor 1.8).
constexpr int kDraw = 4;

PlantedOrbit planted_orbit() {
  PlantedOrbit o;
  o.set = small_generic_set(5);
  std::mt19937_64 rng(2024);
  mechanism::PlantedTask planted = mechanism::plant_task(rng).value();
  for (int d = 0; d < kDraw; ++d) planted = mechanism::plant_task(rng).value();
  o.task = mechanism::task_parameters(planted.tasks);
  const PlantedPreimage path = planted_preimage(o.task, planted.linkage, o.set, kSeed);
  EXPECT_TRUE(path.ok());
  o.linkage = path.linkage();
  o.preimage = path.preimage;
  o.members.resize(60);
  EXPECT_TRUE(mechanism::StephensonGroupAction().orbit(path.at_task.x.data(), o.members.data()));
  const Route route = synthesis_route(o.set, o.task, homotopy::gamma_from_seed(kSeed), SynthesisOptions().final_stretch);
  const TrackingSpace space(o.set);
  const homotopy::ParameterHomotopy final_stretch(space.system(), route.final_stretch.from, route.final_stretch.to,
                                                  route.final_stretch.gamma);
  homotopy::Tracker refine(final_stretch, kFinalStretchTracker);
  for (int k = 0; k < 6; ++k) {
    const homotopy::PathResult r = refine.refine(o.members.data() + 10 * k, 0.0);
    EXPECT_TRUE(homotopy::is_success(r.code)) << "member " << k;
    o.condition.push_back(r.condition);
  }
  // Among the cognate triple (members 0-2; 3-5 are the same geometries relabelled).
  o.worst = static_cast<std::size_t>(std::max_element(o.condition.begin(), o.condition.begin() + 3) - o.condition.begin());
  o.best = static_cast<std::size_t>(std::min_element(o.condition.begin(), o.condition.begin() + 3) - o.condition.begin());
  return o;
}

// The distance from x to the nearest member of the orbit, relative to max(1, |x|).
double orbit_distance(const std::vector<Complex>& members, const Complex* x) {
  double best = 1e300;
  for (int k = 0; k < 6; ++k) {
    double d = 0, scale = 1;
    for (int i = 0; i < 10; ++i) d = std::max(d, std::abs(x[i] - members[10 * k + i])), scale = std::max(scale, std::abs(x[i]));
    best = std::min(best, d / scale);
  }
  return best;
}

// The final-stretch setup for rescue_by_cognates: the homotopy and the middle point of the worst member.
struct FinalStretch {
  Route route;
  TrackingSpace space;
  homotopy::ParameterHomotopy homotopy;
  std::vector<Complex> middle;  // of the worst member

  explicit FinalStretch(const PlantedOrbit& o)
      : route(synthesis_route(o.set, o.task, homotopy::gamma_from_seed(kSeed), SynthesisOptions().final_stretch)),
        space(o.set),
        homotopy(space.system(), route.final_stretch.from, route.final_stretch.to, route.final_stretch.gamma) {
    const homotopy::ParameterHomotopy back(space.system(), route.final_stretch.to, route.final_stretch.from,
                                           1.0 / route.final_stretch.gamma);
    homotopy::Tracker tracker(back, kPreimageTracker);
    const homotopy::PathResult r = tracker.track(o.members.data() + 10 * o.worst);
    EXPECT_TRUE(homotopy::is_success(r.code));
    middle = r.x;
  }
};

homotopy::SolveOptions two_threads() {
  homotopy::SolveOptions solve;
  solve.threads = 2;
  return solve;
}

TEST(CognateRescue, RefinesTheCognatesOfASingularEndpointAtTheTask) {
  const PlantedOrbit o = planted_orbit();
  ASSERT_GT(o.condition[o.worst], 4 * o.condition[o.best]);
  FinalStretch f(o);
  // Between the two: the worst member is singular at the task, its best conditioned cognate is not.
  homotopy::TrackerOptions at_task = kFinalStretchTracker;
  at_task.precision.max_condition = std::sqrt(o.condition[o.worst] * o.condition[o.best]);
  homotopy::Tracker refine(f.homotopy, at_task);
  StoppedPath stopped{7, refine.refine(o.members.data() + 10 * o.worst, 0.0)};
  ASSERT_EQ(stopped.result.code, homotopy::PathCode::singular);

  const CognateRescue rescue = rescue_by_cognates(
      f.homotopy, {stopped}, [&](std::size_t path) {
        EXPECT_EQ(path, 7u);
        return f.middle.data();
      },
      two_threads(), at_task, at_task);
  ASSERT_EQ(rescue.endpoints.size(), 1u);
  const homotopy::PathResult& e = rescue.endpoints[0];
  ASSERT_TRUE(homotopy::is_success(e.code)) << homotopy::to_string(e.code);
  EXPECT_EQ(rescue.rescued, 1u);
  EXPECT_EQ(rescue.tracked, 0u);  // refined where it ended, not tracked again
  EXPECT_LT(orbit_distance(o.members, e.x.data()), 1e-10);
  EXPECT_NEAR(e.condition, o.condition[o.best], 1e-3 * o.condition[o.best]);  // the best conditioned cognate
}

TEST(CognateRescue, TracksTheCognatesFromTheMiddlePointOfAPathThatStoppedShort) {
  const PlantedOrbit o = planted_orbit();
  FinalStretch f(o);
  // Stopped at t = 0.3, somewhere off the path: only the middle point is of use.
  StoppedPath stopped{0, {}};
  stopped.result.x = f.middle;
  stopped.result.t = 0.3;
  stopped.result.code = homotopy::PathCode::step_too_small;
  const homotopy::TrackerOptions careful = kFinalStretchTracker;
  const CognateRescue rescue = rescue_by_cognates(
      f.homotopy, {stopped}, [&](std::size_t) { return f.middle.data(); }, two_threads(), careful, careful);
  const homotopy::PathResult& e = rescue.endpoints.at(0);
  ASSERT_TRUE(homotopy::is_success(e.code)) << homotopy::to_string(e.code);
  EXPECT_EQ(rescue.rescued, 1u);
  EXPECT_EQ(rescue.tracked, 2u);  // kappa1 and kappa2 of the middle point
  EXPECT_LT(orbit_distance(o.members, e.x.data()), 1e-10);
  EXPECT_GT(rescue.steps, 0u);
}

TEST(CognateRescue, LeavesAnOrbitThatIsSingularInEveryCognate) {
  const PlantedOrbit o = planted_orbit();
  FinalStretch f(o);
  homotopy::TrackerOptions strict = kFinalStretchTracker;
  strict.precision.max_condition = 0.5 * *std::min_element(o.condition.begin(), o.condition.end());
  homotopy::Tracker refine(f.homotopy, strict);
  const StoppedPath stopped{0, refine.refine(o.members.data() + 10 * o.worst, 0.0)};
  ASSERT_EQ(stopped.result.code, homotopy::PathCode::singular);
  const CognateRescue rescue = rescue_by_cognates(
      f.homotopy, {stopped}, [&](std::size_t) { return f.middle.data(); }, two_threads(), strict, strict);
  EXPECT_FALSE(homotopy::is_success(rescue.endpoints.at(0).code));
  EXPECT_EQ(rescue.rescued, 0u);
  EXPECT_EQ(rescue.tracked, 2u);  // refined, then tracked from the middle point, in vain
}

// Synthesis from a set whose one path is the planted orbit's worst conditioned member, with the final
// trackers' max_condition between it and the best: tracked from the stored member (no choice of the
// starting cognate), the planted linkage is found through a cognate; with the default choice, the path
// starts from a cognate that needs no rescue.
TEST(CognateRescue, SynthesisFindsAPlantedLinkageThroughACognate) {
  const PlantedOrbit o = planted_orbit();
  ASSERT_GT(o.condition[o.worst], 4 * o.condition[o.best]);
  GenericSet one = o.set;
  std::vector<Complex> preimages(60);
  ASSERT_TRUE(mechanism::StephensonGroupAction().orbit(o.preimage.x.data(), preimages.data()));
  one.representatives.assign(preimages.begin() + 10 * static_cast<std::ptrdiff_t>(o.worst),
                             preimages.begin() + 10 * static_cast<std::ptrdiff_t>(o.worst) + 10);
  SynthesisOptions options;
  options.threads = 2;
  options.seed = kSeed;
  options.route_candidates = 1;
  const double between = std::sqrt(o.condition[o.worst] * o.condition[o.best]);
  for (homotopy::TrackerOptions* t : options.final_stretch_trackers()) t->precision.max_condition = between;
  for (const bool choose : {false, true}) {
    options.best_conditioned_start = choose;
    const SynthesisResult result = synthesize(o.task, one, options);
    EXPECT_EQ(result.summary.paths, 1u);
    EXPECT_EQ(result.summary.cognate_rescued, choose ? 0u : 1u) << "choice " << choose;
    EXPECT_EQ(result.summary.singular, 0u);
    EXPECT_EQ(result.summary.finite_nonsingular, 6u);
    EXPECT_LT(testing::nearest_linkage(result, o.linkage), 1e-8);
  }
}

// From a task-space set a path at infinity is tried in its cognates without the stop norm, so an orbit
// whose members all pass it and come back finite is found. At real tasks they pass it in mid-arc
// (docs/benchmarks.md, "Thirteenth session"); here the final trackers' stop norm lies below every member's
// size at the task, so that every member passes it on its way there.
TEST(CognateRescue, SynthesisFromATaskSpaceSetTracksCognatesPastTheStopNorm) {
  const GenericSet set = testing::small_task_space_set(4);
  std::mt19937_64 rng(2024);
  const mechanism::PlantedTask planted = mechanism::plant_task(rng).value();
  const mechanism::Parameters task = mechanism::task_parameters(planted.tasks);
  const PlantedPreimage path = planted_preimage(task, planted.linkage, set, kSeed);
  ASSERT_TRUE(path.ok());
  std::vector<Complex> members(60);
  ASSERT_TRUE(mechanism::StephensonGroupAction().orbit(path.at_task.x.data(), members.data()));
  double smallest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 6; ++k) {
    double size = 0;
    for (int i = 0; i < 10; ++i) size = std::max(size, std::abs(members[10 * k + i]));
    smallest = std::min(smallest, size);
  }
  GenericSet one = set;
  one.representatives = path.preimage.x;
  SynthesisOptions options;
  options.threads = 2;
  options.seed = kSeed;
  options.route_candidates = 1;
  for (homotopy::TrackerOptions* t : options.final_stretch_trackers()) t->divergence.stop_norm = 0.5 * smallest;
  const SynthesisResult result = synthesize(task, one, options);
  EXPECT_EQ(result.summary.paths, 1u);
  EXPECT_EQ(result.summary.cognate_rescued, 1u);
  EXPECT_EQ(result.summary.at_infinity, 0u);
  EXPECT_EQ(result.summary.finite_nonsingular, 6u);
  EXPECT_LT(testing::nearest_linkage(result, path.linkage()), 1e-8);
}

// A first-stretch path that fails for good loses its orbit at the middle point unless another member of
// its start's orbit gets there. The first stretch's trackers stop every path whose |x| passes a limit (at
// infinity); an orbit of a small set is stored as a member whose path that stops, where another member's
// path stays below the limit (both checked by tracking them alone). Synthesis reaches the orbit through the
// other member and ends as it does from that member itself with the trackers as they are.
TEST(CognateRescue, AFirstStretchPathThatFailsReachesItsOrbitThroughACognate) {
  // On one thread, so that the orbits monodromy finds first, and their members, are the same every run.
  GenericSetOptions generic;
  generic.threads = 1;
  generic.seed = 7;
  generic.target_orbits = 12;
  TaskSpaceSetOptions derive;
  derive.threads = 1;
  const GenericSet set = derive_task_space_set(compute_generic_set(generic), derive);
  std::mt19937_64 rng(2024);
  const mechanism::Parameters task = mechanism::task_parameters(mechanism::plant_task(rng).value().tasks);
  SynthesisOptions options;
  options.threads = 2;
  options.seed = kSeed;
  options.route_candidates = 1;
  const Route route = synthesis_route(set, task, homotopy::gamma_from_seed(kSeed), options.final_stretch);
  const TrackingSpace space(set);
  const homotopy::ParameterHomotopy first(space.system(), route.first_stretch.from, route.first_stretch.to,
                                          route.first_stretch.gamma);
  const mechanism::StephensonGroupAction group;
  std::vector<Complex> members(60), stored, reaching;
  double limit = 0;
  for (const auto& x : set.representative_rows()) {
    if (!group.orbit(x.data(), members.data())) continue;
    double sizes[6];
    for (int k = 0; k < 6; ++k) {
      sizes[k] = 0;
      for (int i = 0; i < 10; ++i) sizes[k] = std::max(sizes[k], std::abs(members[10 * k + i]));
    }
    const int big = static_cast<int>(std::max_element(sizes, sizes + 6) - sizes);
    homotopy::TrackerOptions limited = options.first_tight_tracker;
    limited.divergence.stop_norm = 0.9 * sizes[big];
    homotopy::Tracker tracker(first, limited);
    if (tracker.track(&members[10 * big]).code != homotopy::PathCode::at_infinity) continue;
    for (int k = 0; k < 6 && reaching.empty(); ++k)
      if (homotopy::is_success(tracker.track(&members[10 * k]).code))
        reaching.assign(members.begin() + 10 * k, members.begin() + 10 * k + 10);
    if (reaching.empty()) continue;
    stored.assign(members.begin() + 10 * big, members.begin() + 10 * big + 10);
    limit = limited.divergence.stop_norm;
    break;
  }
  ASSERT_FALSE(stored.empty()) << "no orbit of the set has members on both sides of a limit";
  GenericSet from_reaching = set, from_stored = set;
  from_reaching.representatives = reaching;
  from_stored.representatives = stored;
  const SynthesisResult reference = synthesize(task, from_reaching, options);
  for (homotopy::TrackerOptions* t : options.first_stretch_trackers()) t->divergence.stop_norm = limit;
  const SynthesisResult result = synthesize(task, from_stored, options);
  EXPECT_EQ(result.summary.paths, 1u);
  EXPECT_EQ(result.summary.first_through_cognates, 1u);
  EXPECT_EQ(reference.summary.first_through_cognates, 0u);
  EXPECT_EQ(result.summary.finite_nonsingular, reference.summary.finite_nonsingular);
  EXPECT_EQ(result.summary.at_infinity, reference.summary.at_infinity);
  EXPECT_EQ(result.summary.singular, reference.summary.singular);
  EXPECT_EQ(result.summary.physical, reference.summary.physical);
}

}  // namespace
}  // namespace sixbar::synthesis
