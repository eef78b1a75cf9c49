#include "homotopy/lockstep_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <vector>

#include "homotopy/parameter_homotopy.h"
#include "homotopy/solve.h"
#include "homotopy/total_degree.h"
#include "test_systems.h"

namespace sixbar::homotopy {
namespace {

using C = std::complex<double>;

double weighted_distance(const std::vector<C>& a, const std::vector<C>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]) / std::max(1.0, std::abs(a[i])));
  return m;
}

// One lock-step run over `paths` (starts from start(path, x)), path `off_path` (if any) started at a point
// off every path. Records, per path, whether it arrived, where, and its steps; feeds lane 2 nothing at
// first (wait) and counts the waits.
struct LaneRun {
  std::vector<int> arrived;
  std::vector<std::vector<C>> x;
  std::vector<C> t;
  std::vector<LockstepTracker::Ending> ending;
  std::vector<double> step;
  std::vector<PathCode> code;
  std::vector<int> steps, rejected;
  int waits = 0, feeds_refused = 0;
};
template <class Start>
LaneRun lockstep_run(const Homotopy& h, const TrackerOptions& options, std::size_t paths, const Start& start,
                 std::size_t off_path = std::numeric_limits<std::size_t>::max()) {
  LockstepTracker tracker(h, options);
  const int n = h.num_variables();
  LaneRun run;
  run.arrived.assign(paths, -1);
  run.x.resize(paths);
  run.t.assign(paths, C(-1.0));
  run.ending.assign(paths, LockstepTracker::Ending::failed);
  run.code.assign(paths, PathCode::success);
  run.step.assign(paths, 0.0);
  run.steps.assign(paths, 0);
  run.rejected.assign(paths, 0);
  std::size_t next = 0;
  std::size_t lane_path[LockstepTracker::kLanes] = {};
  LockstepTracker::Callbacks cb;
  cb.feed = [&](int lane, Complex* x) {
    if (lane == 2 && run.feeds_refused < 3) {  // a lane with nothing to do for a while
      ++run.feeds_refused;
      return LockstepTracker::Feed::wait;
    }
    if (next >= paths) return LockstepTracker::Feed::none;
    lane_path[lane] = next;
    start(next, x);
    if (next == off_path)
      for (int i = 0; i < n; ++i) x[i] = C(10.0 + i, -3.0);
    ++next;
    return LockstepTracker::Feed::path;
  };
  cb.done = [&](int lane, const Complex* x, const LockstepTracker::Stop& stop) {
    const LockstepTracker::Ending ending = stop.ending;
    const PathCode code = stop.code;
    const C t = stop.t;
    const int steps = stop.steps, rejected = stop.rejected;
    const bool arrived = ending == LockstepTracker::Ending::arrived;
    EXPECT_EQ(arrived, t == C(0.0));
    run.step[lane_path[lane]] = stop.step;
    const std::size_t path = lane_path[lane];
    EXPECT_EQ(run.arrived[path], -1) << "path " << path << " ended twice";
    run.arrived[path] = arrived ? 1 : 0;
    run.ending[path] = ending;
    run.code[path] = code;
    run.x[path].assign(x, x + n);
    run.t[path] = t;
    run.steps[path] = steps;
    run.rejected[path] = rejected;
  };
  cb.wait = [&] { ++run.waits; };
  tracker.run(cb);
  return run;
}

// katsura-5 from its total-degree start: 32 paths, every one to a distinct nonsingular solution. Each
// path the lock-step tracker brings to t = 0 is, once refined, the endpoint Tracker finds on that path;
// a lane fed nothing for a while holds the others up in nothing.
TEST(LockstepTracker, ArrivesWhereTrackerDoesOnEveryPath) {
  const testing::Katsura system(5);
  const TotalDegreeHomotopy h(system, {}, gamma_from_seed(3));
  const TrackerOptions options;
  const std::size_t paths = h.num_paths();
  ASSERT_EQ(paths, 32u);
  const LaneRun run = lockstep_run(h, options, paths, [&](std::size_t p, Complex* x) { h.start_solution(p, x); });
  Tracker tracker(h, options);
  std::vector<std::vector<C>> found;
  for (std::size_t p = 0; p < paths; ++p) {
    ASSERT_EQ(run.arrived[p], 1) << "path " << p;
    EXPECT_EQ(run.t[p], C(0.0)) << "path " << p;
    EXPECT_GT(run.steps[p], 5) << "path " << p;
    const PathResult refined = tracker.refine(run.x[p].data(), 0.0);
    ASSERT_TRUE(is_success(refined.code)) << "path " << p;
    std::vector<C> start(6);
    h.start_solution(p, start.data());
    const PathResult reference = tracker.track(start.data());
    ASSERT_TRUE(is_success(reference.code)) << "path " << p;
    EXPECT_LT(weighted_distance(reference.x, refined.x), 1e-10) << "path " << p;
    for (const auto& other : found) EXPECT_GT(weighted_distance(other, refined.x), 1e-6) << "path " << p;
    found.push_back(refined.x);
  }
  EXPECT_EQ(found.size(), 32u);
  EXPECT_EQ(run.feeds_refused, 3);
  EXPECT_EQ(run.waits, 0);  // the other lanes had paths all along
}

// A path started off every path cannot be corrected: it fails on the way as Tracker's would (its steps
// rejected down to min_step: step_too_small), while the paths beside it in the other lanes arrive, and
// Tracker::after_failure takes it on (here, without a double-double pass, to the same code).
TEST(LockstepTracker, APathThatCannotBeTrackedStopsInItsOwnLane) {
  const testing::Katsura system(4);
  const TotalDegreeHomotopy h(system, {}, gamma_from_seed(5));
  TrackerOptions options;
  options.step.min_step = 1e-6;
  const std::size_t paths = h.num_paths();
  const std::size_t off = 5;
  const LaneRun run = lockstep_run(h, options, paths, [&](std::size_t p, Complex* x) { h.start_solution(p, x); }, off);
  Tracker tracker(h, options);
  for (std::size_t p = 0; p < paths; ++p) {
    if (p == off) {
      EXPECT_EQ(run.ending[p], LockstepTracker::Ending::failed);
      EXPECT_EQ(run.code[p], PathCode::step_too_small);
      EXPECT_GT(run.rejected[p], 10);
      TrackerOptions double_only = options;
      double_only.precision.double_double_pass = false;
      Tracker plain(h, double_only);
      std::vector<C> start(5);
      h.start_solution(p, start.data());
      const PathResult after = plain.after_failure(run.x[p].data(), run.t[p], run.code[p], run.steps[p],
                                                   run.rejected[p], start.data(), 1.0, 0.0);
      EXPECT_EQ(after.code, PathCode::step_too_small);
      EXPECT_EQ(after.steps, run.steps[p]);
      EXPECT_EQ(after.t, run.t[p]);
      continue;
    }
    ASSERT_EQ(run.arrived[p], 1) << "path " << p;
    EXPECT_TRUE(is_success(tracker.refine(run.x[p].data(), 0.0).code)) << "path " << p;
  }
}

// Where Tracker's tests for infinity would begin (here large_norm), a path is handed back after the step
// that crossed it, at a point beyond it and short of t = 0, with the step it would take next; Tracker,
// resumed from there with that step, ends it where it ends the whole path.
TEST(LockstepTracker, HandsBackPathsPastTheNormOfTheTestsForInfinity) {
  const testing::Katsura system(5);
  const TotalDegreeHomotopy h(system, {}, gamma_from_seed(3));
  TrackerOptions options;
  options.divergence.large_norm = 1.5;
  const std::size_t paths = h.num_paths();
  const LaneRun run = lockstep_run(h, options, paths, [&](std::size_t p, Complex* x) { h.start_solution(p, x); });
  Tracker tracker(h, TrackerOptions{});
  int handed_back = 0;
  for (std::size_t p = 0; p < paths; ++p) {
    if (run.arrived[p] == 1) continue;
    EXPECT_EQ(run.ending[p], LockstepTracker::Ending::handed_back) << "path " << p;
    ++handed_back;
    double norm = 0;
    for (const C& v : run.x[p]) norm = std::max(norm, std::abs(v));
    EXPECT_GT(norm, 1.5) << "path " << p;
    EXPECT_GT(run.t[p].real(), 0.0) << "path " << p;
    EXPECT_LT(run.t[p].real(), 1.0) << "path " << p;
    std::vector<C> start(6);
    h.start_solution(p, start.data());
    const PathResult whole = tracker.track(start.data());
    EXPECT_GT(run.step[p], 0.0) << "path " << p;
    const PathResult resumed = tracker.resume(run.x[p].data(), run.t[p], 0.0, run.step[p], false);
    ASSERT_TRUE(is_success(whole.code)) << "path " << p;
    ASSERT_TRUE(is_success(resumed.code)) << "path " << p;
    EXPECT_LT(weighted_distance(whole.x, resumed.x), 1e-10) << "path " << p;
  }
  EXPECT_GT(handed_back, 0);
  EXPECT_LT(handed_back, static_cast<int>(paths));
}

// Round-off the chord iteration cannot get below in double (NoisyQuadratic, 1e13 unit roundoffs): with
// residual_refinement_below the lanes go on with residuals in double-double, as Tracker does, and both
// paths arrive at their roots; without it they fail short of t = 0 (step_too_small), as Tracker's do.
TEST(LockstepTracker, RoundOffIsMetWithResidualsInDoubleDouble) {
  const testing::NoisyQuadratic system(1e13);
  const TotalDegreeHomotopy h(system, {}, gamma_from_seed(2));
  TrackerOptions plain;
  plain.precision.double_double_pass = false;
  plain.step.min_step = 1e-9;
  TrackerOptions refined = plain;
  refined.corrector.residual_refinement_below = 1e-4;
  auto start = [&](std::size_t p, Complex* x) { h.start_solution(p, x); };
  const LaneRun without = lockstep_run(h, plain, 2, start), with = lockstep_run(h, refined, 2, start);
  Tracker tracker(h, refined);
  for (std::size_t p = 0; p < 2; ++p) {
    EXPECT_EQ(without.ending[p], LockstepTracker::Ending::failed) << "path " << p;
    EXPECT_EQ(without.code[p], PathCode::step_too_small) << "path " << p;
    EXPECT_GT(without.t[p].real(), 0.0) << "path " << p;
    ASSERT_EQ(with.arrived[p], 1) << "path " << p;
    const PathResult r = tracker.refine(with.x[p].data(), 0.0);
    ASSERT_TRUE(is_success(r.code)) << "path " << p;
    const double root = std::abs(r.x[0] - 1.1) < 0.5 ? 1.1 : 2.3;
    EXPECT_LT(std::abs(r.x[0] - root), 1e-12) << "path " << p;
  }
  EXPECT_NE(std::abs(with.x[0][0] - 1.1) < 0.5, std::abs(with.x[1][0] - 1.1) < 0.5);  // both roots
}

// Katsura with parameters, declaring lane evaluation (the default one, lane by lane) so that track_paths
// takes the lock-step workers.
class LaneKatsura : public testing::Katsura {
 public:
  explicit LaneKatsura(int n) : Katsura(n, true) {}
  bool has_line_lanes() const override { return true; }
};

// A parameter homotopy between two generic members of katsura-6 (64 solutions): track_paths in lock-step
// ends every path where the fiber lanes do, with the same counts, on one and on two threads.
TEST(LockstepTracker, TrackPathsInLockstepFindsTheSameEndpoints) {
  const LaneKatsura system(6);
  const int n = system.num_variables();
  std::mt19937_64 rng(17);
  std::normal_distribution<double> g;
  std::vector<C> p0(n), p1(n);
  for (auto& v : p0) v = C(g(rng), g(rng));
  for (auto& v : p1) v = C(g(rng), g(rng));
  SolveOptions options;
  options.threads = 1;
  std::vector<std::vector<C>> starts;
  solve_total_degree(system, p0, options, [&](const Endpoint& e) {
    if (is_success(e.result.code) && !e.duplicate) starts.push_back(e.result.x);
  });
  ASSERT_EQ(starts.size(), 64u);
  const ParameterHomotopy h(system, p0, p1, gamma_from_seed(9));
  ASSERT_TRUE(h.has_lanes());
  auto run = [&](bool lockstep, int threads, SolveSummary& summary) {
    SolveOptions o;
    o.threads = threads;
    o.lockstep = lockstep;
    std::vector<std::vector<C>> ends(starts.size());
    summary = track_paths(
        h, starts.size(), [&](std::size_t p, Complex* x) { std::copy(starts[p].begin(), starts[p].end(), x); }, o,
        [&](const Endpoint& e) {
          EXPECT_TRUE(is_success(e.result.code)) << "path " << e.path;
          ends[e.path] = e.result.x;
        });
    return ends;
  };
  SolveSummary fibers, lock1, lock2;
  const auto reference = run(false, 1, fibers);
  const auto one = run(true, 1, lock1);
  const auto two = run(true, 2, lock2);
  EXPECT_EQ(fibers.nonsingular_finite, 64u);
  EXPECT_EQ(lock1.nonsingular_finite, 64u);
  EXPECT_EQ(lock2.nonsingular_finite, 64u);
  EXPECT_GT(lock1.steps, 64u * 5);
  EXPECT_EQ(lock1.steps, lock2.steps);  // a path's steps do not depend on its lane or thread
  for (std::size_t p = 0; p < starts.size(); ++p) {
    EXPECT_LT(weighted_distance(reference[p], one[p]), 1e-10) << "path " << p;
    EXPECT_EQ(one[p], two[p]) << "path " << p;
  }
}

}  // namespace
}  // namespace sixbar::homotopy
