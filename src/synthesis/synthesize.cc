#include "synthesis/synthesize.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "homotopy/deflated_newton.h"
#include "homotopy/distinct_endpoints.h"
#include "homotopy/parameter_homotopy.h"
#include "homotopy/solution_store.h"
#include "mechanism/symmetry.h"
#include "synthesis/cognate_choice.h"
#include "synthesis/cognate_rescue.h"
#include "synthesis/route.h"
#include "synthesis/route_pilot.h"
#include "synthesis/tracking_space.h"

namespace sixbar::synthesis {

homotopy::TrackerOptions SynthesisOptions::first_tracker_options() {
  // Generic parameters to a generic point of the arc: as loose as monodromy's tracking
  // (GenericSetOptions::monodromy_tracker_options); a jump is caught as a duplicate endpoint.
  homotopy::TrackerOptions o;
  // Every first-stretch endpoint is nonsingular at a generic point, so a jump shows as a duplicate and is
  // retracked (first_retry_tracker): the step control can be loose (docs/benchmarks.md).
  o.predictor_target = 3e-3;
  o.max_first_correction = 0.1;
  o.newton_tolerance = 1e-6;
  o.endgame_start = 1e-6;
  // Every endpoint there is nonsingular: kept straight, whatever its condition (refinement checks it).
  o.finish_condition = std::numeric_limits<double>::infinity();
  o.double_double_resume = true;
  // Near a real task Newton updates in double stall at the round-off of the degree-8 terms, above
  // newton_tolerance: accept them there rather than shrink the step to nothing (docs/benchmarks.md).
  o.accept_noise_below = 1e-7;
  return o;
}

homotopy::TrackerOptions SynthesisOptions::first_tight_tracker_options() {
  // The defaults with steps aimed 1000 times tighter (first_retry_tracker: 1e-4), double-double where
  // double fails: for the few pairs of paths that the retry tracker too ended in one orbit, and the
  // paths it failed on.
  homotopy::TrackerOptions o;
  o.predictor_target = 1e-7;
  o.max_first_correction = 1e-4;
  o.max_steps = 40000;
  return o;
}

homotopy::TrackerOptions SynthesisOptions::careful_tracker_options() {
  homotopy::TrackerOptions o;
  // The loosest target that lost nothing on planted tasks (docs/benchmarks.md).
  o.predictor_target = 1e-5;
  o.max_first_correction = 1e-3;
  o.endgame_start = 1e-12;  // no endgame: see the note on SynthesisOptions
  // An endpoint tracked straight to the task is kept whatever its condition, for refinement to classify:
  // a real task's finite endpoints (condition 1e6..1e12) would otherwise all go on to Cauchy loops.
  o.finish_condition = std::numeric_limits<double>::infinity();
  // Paths to badly conditioned physical solutions need thousands of steps; diverging ones stop earlier.
  o.max_steps = 10000;
  o.double_double_pass = false;  // the retry below retracks the few paths that need it
  o.residual_refinement_below = 1e-6;
  // Late and cautious enough that finite endpoints at |x| ~ 1e2 that grow for a decade are not lost.
  o.divergence_test_norm = 100;
  o.divergence_test_samples = 3;
  // Past |x| = large_norm a path gets large_norm_steps more and is then counted at infinity, not retried:
  // diverging paths crawl there, the rare finite endpoints at |x| ~ 1e3 need ~2300 (docs/benchmarks.md).
  o.large_norm = 100;
  o.large_norm_steps = 3000;
  // Paths that crawl there on a power law |x| ~ |t|^-1 are ended by the stall test, which no finite
  // endpoint trips (docs/benchmarks.md).
  o.stall_ratio = 0.5;
  o.stall_window = 200;
  o.stop_norm = 1e4;  // at infinity at once
  return o;
}

homotopy::TrackerOptions SynthesisOptions::task_space_tracker_options() {
  // From a task-space set nearly every path ends finite, some far out: the tests for infinity start only
  // at |x| = 1e6 (docs/benchmarks.md).
  homotopy::TrackerOptions o = careful_tracker_options();
  o.stop_norm = 1e8;
  o.divergence_test_norm = 1e6;
  o.large_norm = 1e6;
  // The loosest corrector that kept the planted linkages and (but for one orbit) the finite ones.
  o.newton_tolerance = 1e-7;
  // A path whose chord iteration keeps failing on a noisy double Jacobian ends finite only in the
  // double-double retry: send it there after 100 such rejections instead of crawling (docs/benchmarks.md).
  o.max_noisy_rejections = 100;
  return o;
}

homotopy::TrackerOptions SynthesisOptions::task_space_quick_tracker_options() {
  // The task-space final tracker with steps aimed 30 times looser. Nothing it does not end finite is lost:
  // such a path is tracked again with task_space_final_tracker, and a jump onto a finite track ends on
  // another path's point, a duplicate that the jump pass retracks (docs/benchmarks.md).
  homotopy::TrackerOptions o = task_space_tracker_options();
  o.predictor_target = 3e-4;
  o.max_first_correction = 3e-2;
  return o;
}

homotopy::TrackerOptions SynthesisOptions::jump_tracker_options() {
  // The careful tracker with steps aimed 100 times tighter (about 2.5 times the steps) and a budget to
  // match, in double-double where double fails: for the few paths that jumped.
  homotopy::TrackerOptions o = careful_tracker_options();
  o.predictor_target = 1e-7;
  o.max_first_correction = 1e-4;
  o.max_steps = 40000;
  o.large_norm_steps = 8000;
  o.double_double_pass = true;
  return o;
}

homotopy::TrackerOptions SynthesisOptions::task_space_jump_tracker_options() {
  homotopy::TrackerOptions o = jump_tracker_options();
  const homotopy::TrackerOptions final_tracker = task_space_tracker_options();
  o.stop_norm = final_tracker.stop_norm;
  o.large_norm = final_tracker.large_norm;
  o.divergence_test_norm = final_tracker.divergence_test_norm;
  return o;
}

homotopy::TrackerOptions SynthesisOptions::preimage_tracker_options() {
  homotopy::TrackerOptions o = careful_tracker_options();
  o.double_double_pass = true;
  o.max_steps = 20000;
  o.stop_norm = std::numeric_limits<double>::infinity();
  o.stall_ratio = 0;
  return o;
}

SynthesisResult synthesize(const mechanism::Parameters& task, const GenericSet& generic, const SynthesisOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const TrackingSpace space(generic);
  const bool task_space = generic.task_space;
  const homotopy::TrackerOptions& final_tracker = task_space ? options.task_space_final_tracker : options.final_tracker;
  const homotopy::TrackerOptions& jump_tracker = task_space ? options.task_space_jump_tracker : options.jump_tracker;
  const homotopy::System& system = space.system();
  mechanism::StephensonGroupAction group;
  const std::vector<std::vector<Complex>> starts = generic.representative_rows();
  const double c = options.final_stretch;
  const RoutePilot pilot = pilot_route(task, generic, options);
  const Route route = synthesis_route(generic, task, homotopy::gamma_from_seed(pilot.seed), c);

  homotopy::SolveOptions solve;
  solve.threads = options.threads;
  solve.lanes = options.lanes;
  solve.progress = options.progress;
  solve.tracker = options.tracker;
  solve.remote = options.remote;
  SynthesisResult result;
  auto& summary = result.summary;
  summary.route_seed = pilot.seed;
  summary.route_candidate = pilot.candidate;
  summary.pilot_paths = pilot.paths;
  summary.seconds_pilot = pilot.seconds;

  // First stretch: the set's parameters to the route's middle point, where the final stretch starts
  // (synthesis/route.h). Every solution there is isolated and nonsingular, so two paths that arrive in one
  // orbit mean a jump (homotopy/distinct_endpoints.h): both are retracked, as are the (rare) failures,
  // with the tracker's defaults (first_retry_tracker), round by round until no two paths share an orbit.
  // One round is not enough: a loose tracker leaves chains of jumps (docs/benchmarks.md).
  const std::size_t num_paths = starts.size();
  std::vector<Complex> near(10 * num_paths);
  std::vector<std::uint8_t> arrived(num_paths, 0);
  std::vector<std::size_t> retrack;
  std::size_t failed = 0, at_infinity = 0, singular = 0;
  const homotopy::ParameterHomotopy first(system, route.first_stretch.from, route.first_stretch.to,
                                          route.first_stretch.gamma);
  solve.lockstep = options.lockstep;
  homotopy::SolveSummary s1 = homotopy::track_paths(
      first, num_paths,
      [&](std::size_t path, Complex* x) { std::copy(starts[path].begin(), starts[path].end(), x); }, solve,
      [&](const homotopy::Endpoint& e) {
        const auto& r = e.result;
        if (!homotopy::is_success(r.code)) return retrack.push_back(e.path);
        std::copy(r.x.begin(), r.x.end(), near.begin() + static_cast<std::ptrdiff_t>(10 * e.path));
        arrived[e.path] = 1;
      });
  double seconds_retracks = 0;
  std::size_t steps_retracks = 0;
  std::size_t double_double_retracks = 0;
  solve.lockstep = false;
  solve.tracker = options.first_retry_tracker;
  std::vector<homotopy::PathCode> retrack_code(num_paths, homotopy::PathCode::success);
  auto track_again = [&](const std::vector<std::size_t>& paths) {
    const homotopy::SolveSummary round = homotopy::track_paths(
        first, paths.size(),
        [&](std::size_t i, Complex* x) { std::copy(starts[paths[i]].begin(), starts[paths[i]].end(), x); }, solve,
        [&](const homotopy::Endpoint& e) {
          const std::size_t path = paths[e.path];
          const auto& r = e.result;
          arrived[path] = homotopy::is_success(r.code) ? 1 : 0;
          retrack_code[path] = r.code;
          if (arrived[path]) std::copy(r.x.begin(), r.x.end(), near.begin() + static_cast<std::ptrdiff_t>(10 * path));
        });
    seconds_retracks += round.seconds;
    steps_retracks += round.steps;
    double_double_retracks += round.double_double;
  };
  const homotopy::RetrackRounds rounds =
      homotopy::retrack_until_distinct(10, retrack, near, arrived, &group, options.duplicate_tolerance, track_again);
  summary.first_retracked = rounds.paths;
  // Paths the retry tracker too ended in one orbit, or failed on: once more with tight steps, since a
  // failure there is a solution at the middle point that no path reaches.
  std::vector<std::size_t> colliding = homotopy::colliding_paths(10, near, arrived, &group, options.duplicate_tolerance);
  std::vector<std::size_t> tight = colliding;
  for (std::size_t path = 0; path < num_paths; ++path)
    if (!homotopy::is_success(retrack_code[path])) tight.push_back(path);
  std::sort(tight.begin(), tight.end());
  tight.erase(std::unique(tight.begin(), tight.end()), tight.end());
  if (!tight.empty()) {
    solve.tracker = options.first_tight_tracker;
    track_again(tight);
    summary.first_retracked += tight.size();
    colliding = homotopy::colliding_paths(10, near, arrived, &group, options.duplicate_tolerance);
  }
  // Paths that failed even so would lose an orbit at the middle point. The group acts along the whole arc,
  // so the other members of the start's orbit reach members of the same orbit at the middle point, along
  // other paths in x: they are tracked with tight steps, and the first to arrive, on an orbit no other
  // path reached, stands for it.
  std::vector<std::size_t> unreached;
  for (std::size_t path = 0; path < num_paths; ++path)
    if (!homotopy::is_success(retrack_code[path])) unreached.push_back(path);
  if (!unreached.empty()) {
    std::vector<Complex> members;
    std::vector<std::size_t> member_path;
    std::vector<Complex> orbit_at_start(60);
    for (const std::size_t path : unreached) {
      if (!group.orbit(starts[path].data(), orbit_at_start.data())) continue;
      for (int k = 1; k < 6; ++k) {
        members.insert(members.end(), orbit_at_start.begin() + 10 * k, orbit_at_start.begin() + 10 * k + 10);
        member_path.push_back(path);
      }
    }
    solve.tracker = options.first_tight_tracker;
    std::vector<std::size_t> claimed;
    const homotopy::SolveSummary round = homotopy::track_paths(
        first, member_path.size(),
        [&](std::size_t i, Complex* x) { std::copy(members.begin() + 10 * i, members.begin() + 10 * i + 10, x); }, solve,
        [&](const homotopy::Endpoint& e) {
          const std::size_t path = member_path[e.path];
          if (arrived[path] || !homotopy::is_success(e.result.code)) return;
          std::copy(e.result.x.begin(), e.result.x.end(), near.begin() + static_cast<std::ptrdiff_t>(10 * path));
          arrived[path] = 1;
          claimed.push_back(path);
        });
    seconds_retracks += round.seconds;
    steps_retracks += round.steps;
    // A member that arrived on an orbit another path reached found nothing that was lost.
    colliding = homotopy::colliding_paths(10, near, arrived, &group, options.duplicate_tolerance);
    bool reverted = false;
    for (const std::size_t path : claimed) {
      if (std::binary_search(colliding.begin(), colliding.end(), path)) {
        arrived[path] = 0;
        reverted = true;
        continue;
      }
      retrack_code[path] = homotopy::PathCode::success;
      ++summary.first_through_cognates;
    }
    if (reverted) colliding = homotopy::colliding_paths(10, near, arrived, &group, options.duplicate_tolerance);
  }
  summary.first_colliding = colliding.size();
  for (const homotopy::PathCode code : retrack_code) {
    if (homotopy::is_success(code)) continue;
    if (code == homotopy::PathCode::at_infinity) {
      ++at_infinity;
    } else if (code == homotopy::PathCode::singular) {
      ++singular;
    } else {
      ++failed;
    }
  }
  std::vector<std::size_t> near_path;
  for (std::size_t path = 0; path < num_paths; ++path)
    if (arrived[path]) near_path.push_back(path);
  summary.seconds_first = s1.seconds + seconds_retracks;
  summary.steps_first = s1.steps + steps_retracks;

  // Final stretch: into the task in double (residuals in double-double where round-off shows, diverging
  // paths stopped by the valuation test or the stop norm); then the paths that stopped short, from where
  // they stopped short, once more with the double-double pass.
  homotopy::SolutionStore finite(10, options.duplicate_tolerance), physical(10, options.duplicate_tolerance);
  // Per stored finite point: the orbit it was stored with (numbered in order of arrival) and the path
  // whose endpoint that orbit is.
  std::vector<std::size_t> orbit_of;
  std::vector<std::size_t> orbit_path;
  std::vector<std::size_t> linkage_orbit;  // per linkage
  std::vector<Complex> orbit(60);
  const homotopy::ParameterHomotopy final_stretch(system, route.final_stretch.from, route.final_stretch.to,
                                                  route.final_stretch.gamma);
  // Each path starts the final stretch from the best conditioned member of its cognate triple at the middle
  // point (synthesis/cognate_choice.h): fewer steps than from the member the set stores.
  if (options.best_conditioned_start)
    choose_best_conditioned_cognates(final_stretch, 1.0, near, near_path, options.threads);
  // Stores the orbit of a finite nonsingular endpoint of `path`: the orbit's number, and whether the
  // endpoint was new (false: the orbit of another path, whose number is returned, and the stored point the
  // endpoint matched).
  struct Stored {
    std::size_t orbit;
    bool inserted;
    std::size_t point;
  };
  constexpr double kNearlyPhysical = 1e4;
  homotopy::Tracker member_refiner(final_stretch, final_tracker);
  auto store = [&](const homotopy::PathResult& r, std::size_t path) -> Stored {
    const int members = group.orbit(r.x.data(), orbit.data()) ? 6 : 1;
    const std::size_t id = orbit_path.size();
    for (int k = 0; k < members; ++k) {
      const Complex* x = orbit.data() + 10 * k;
      auto [index, inserted] = finite.insert(x);
      if (!inserted) {
        if (k == 0) return {orbit_of[index], false, index};
        continue;
      }
      if (k == 0) {
        orbit_path.push_back(path);
        if (options.keep_finite) result.finite.insert(result.finite.end(), x, x + 10);
      }
      orbit_of.push_back(id);
      mechanism::Unknowns u;
      std::copy(x, x + 10, u.begin());
      if (!mechanism::is_physical(u, options.physical_tolerance)) {
        // The other members are the group's maps of the endpoint, rational maps that can magnify its
        // rounding: one that is nearly physical is refined at the task before it is judged (docs/benchmarks.md).
        if (k == 0 || !mechanism::is_physical(u, kNearlyPhysical * options.physical_tolerance)) continue;
        const homotopy::PathResult refined = member_refiner.refine(x, 0.0);
        if (!homotopy::is_success(refined.code)) continue;
        std::copy(refined.x.begin(), refined.x.end(), u.begin());
        if (!mechanism::is_physical(u, options.physical_tolerance)) continue;
      }
      if (!physical.insert(u.data()).second) continue;
      result.linkages.push_back({mechanism::linkage_from_unknowns(u), path, k, mechanism::relative_residual(u, task),
                                 r.condition});
      linkage_orbit.push_back(id);
    }
    return {id, true, 0};
  };
  // Two paths cannot end at one nonsingular point: one of them jumped, and a solution was missed. Both
  // are retracked below with tighter step control.
  auto accept = [&](const homotopy::PathResult& r, std::size_t path) {
    const Stored stored = store(r, path);
    if (stored.inserted) return;
    double distance = 0, scale = 1;
    for (int k = 0; k < 10; ++k) {
      distance = std::max(distance, std::abs(r.x[k] - finite[stored.point][k]));
      scale = std::max(scale, std::abs(r.x[k]));
    }
    result.duplicates.push_back({path, orbit_path[stored.orbit], distance / scale, r.condition});
  };
  auto norm_of = [](const std::vector<Complex>& x) {
    double n = 0;
    for (const auto& v : x) n = std::max(n, std::abs(v));
    return n;
  };
  // A final-stretch path that did not end finite: at infinity, singular, or stopped short of the task
  // below large_norm (retried; if the retries too stop short, failed, or singular close to the task).
  enum class Stopped { diverged, singular_point, short_of_task };
  auto classify_stopped = [&](const homotopy::PathResult& r) {
    if (r.code == homotopy::PathCode::at_infinity || norm_of(r.x) > final_tracker.stop_norm)
      return Stopped::diverged;
    if (r.code == homotopy::PathCode::singular) return Stopped::singular_point;
    if (norm_of(r.x) > final_tracker.large_norm) return Stopped::diverged;  // out of steps, growing
    return Stopped::short_of_task;
  };
  // Counts a path that stopped short of the task for good: without an endgame, one that stops close to
  // t = 0 meets a singular endpoint.
  auto count_stopped = [&](const homotopy::PathResult& r, Stopped how) {
    switch (how) {
      case Stopped::diverged: ++at_infinity; break;
      case Stopped::singular_point: ++singular; break;
      case Stopped::short_of_task: std::abs(r.t) < 1e-3 * c ? ++singular : ++failed; break;
    }
  };
  // Paths that ended singular or stopped short of the task for good (from a task-space set, at infinity
  // too), with where they ended: tried in the cognates of their orbits (below) before they are counted.
  struct Unresolved {
    StoppedPath stopped;
    Stopped how;
  };
  std::vector<Unresolved> unresolved;
  std::vector<std::size_t> retry;  // indices into near_path
  std::vector<Complex> retry_x;    // where each stopped, 10 values a path
  std::vector<Complex> retry_t;
  // The start of the i-th path of a pass over the final stretch: the middle point of path paths[i].
  auto start_at = [&](const std::vector<std::size_t>& paths) {
    return [&, paths_ptr = &paths](std::size_t i, Complex* x) {
      const auto from = near.begin() + static_cast<std::ptrdiff_t>(10 * (*paths_ptr)[i]);
      std::copy(from, from + 10, x);
    };
  };
  auto stopped_short = [&](const homotopy::PathResult& r, std::size_t i) {
    retry.push_back(i);
    retry_x.insert(retry_x.end(), r.x.begin(), r.x.end());
    retry_t.push_back(r.t);
  };
  // From a task-space set nearly every path ends finite: a quick pass first (task_space_quick_tracker),
  // then the careful one for the paths it did not end finite. A path that stopped short goes to the retry
  // as from the careful pass; whatever the retry does not end finite is tracked over the whole stretch
  // again with the careful tracker (below), so a path that jumped in the quick pass is caught either way.
  std::vector<std::size_t> careful;  // indices into near_path
  homotopy::SolveSummary s2q;
  if (task_space) {
    solve.tracker = options.task_space_quick_tracker;
    solve.lockstep = options.lockstep;
    s2q = homotopy::track_paths(
        final_stretch, near_path.size(), start_at(near_path), solve, [&](const homotopy::Endpoint& e) {
          const auto& r = e.result;
          if (r.code == homotopy::PathCode::success) return accept(r, near_path[e.path]);
          if (classify_stopped(r) == Stopped::short_of_task) return stopped_short(r, e.path);
          careful.push_back(e.path);
        });
    std::sort(careful.begin(), careful.end());
  } else {
    careful.reserve(near_path.size());
    for (std::size_t i = 0; i < near_path.size(); ++i) careful.push_back(i);
  }
  std::vector<std::size_t> careful_paths(careful.size());
  for (std::size_t k = 0; k < careful.size(); ++k) careful_paths[k] = near_path[careful[k]];
  solve.lockstep = false;
  solve.tracker = final_tracker;
  homotopy::SolveSummary s2 = homotopy::track_paths(
      final_stretch, careful.size(), start_at(careful_paths), solve, [&](const homotopy::Endpoint& e) {
        const auto& r = e.result;
        if (r.code == homotopy::PathCode::success) return accept(r, careful_paths[e.path]);
        const Stopped how = classify_stopped(r);
        if (how == Stopped::short_of_task) return stopped_short(r, careful[e.path]);
        if (how == Stopped::diverged && !task_space) return count_stopped(r, how);
        unresolved.push_back({{careful_paths[e.path], r}, how});
      });
  // The retry starts where the path stopped (a planted linkage of condition 1.7e12 was lost when it
  // retracked the whole stretch: its path stopped at t = 2e-12 short of it in double, and from there the
  // double-double pass reaches it in 100 steps); a path that does not end finite so is retracked once
  // more over the whole stretch (that found a finite endpoint the resumed path missed, of 40,000 paths).
  solve.tracker.double_double_pass = true;
  solve.tracker.double_double_resume = true;
  solve.tracker.max_steps = task_space ? options.task_space_retry_max_steps : options.retry_max_steps;
  solve.start_time = [&](std::size_t i) { return retry_t[i]; };
  std::vector<std::size_t> again;  // indices into retry
  std::vector<homotopy::PathResult> resumed(retry.size());
  homotopy::SolveSummary s3 = homotopy::track_paths(
      final_stretch, retry.size(),
      [&](std::size_t i, Complex* x) {
        std::copy(retry_x.begin() + static_cast<std::ptrdiff_t>(10 * i),
                  retry_x.begin() + static_cast<std::ptrdiff_t>(10 * i + 10), x);
      },
      solve, [&](const homotopy::Endpoint& e) {
        if (e.result.code == homotopy::PathCode::success) return accept(e.result, near_path[retry[e.path]]);
        resumed[e.path] = e.result;
        again.push_back(e.path);
      });
  solve.start_time = nullptr;
  std::vector<std::size_t> again_paths(again.size());
  for (std::size_t k = 0; k < again.size(); ++k) again_paths[k] = near_path[retry[again[k]]];
  homotopy::SolveSummary s4 = homotopy::track_paths(
      final_stretch, again.size(), start_at(again_paths), solve, [&](const homotopy::Endpoint& e) {
        const auto& whole = e.result;
        if (whole.code == homotopy::PathCode::success) return accept(whole, again_paths[e.path]);
        const auto& r = resumed[again[e.path]];  // the resumed attempt got further
        const Stopped how = classify_stopped(r);
        if (how == Stopped::diverged && !task_space) return count_stopped(r, how);
        unresolved.push_back({{again_paths[e.path], r}, how});
      });

  // Every path that ended singular or stopped short of the task, and from a task-space set (where a path
  // at infinity is rare) every path at infinity too, is tried in the cognates of its orbit
  // (synthesis/cognate_rescue.h): the tracked member of an orbit can end singular where its cognates do
  // not. The cognates of an endpoint at the task are refined with the retry's tracker, the others
  // tracked from the middle point with the final tracker and its double-double pass.
  std::sort(unresolved.begin(), unresolved.end(),
            [](const Unresolved& a, const Unresolved& b) { return a.stopped.path < b.stopped.path; });
  std::vector<StoppedPath> stopped;
  stopped.reserve(unresolved.size());
  for (const Unresolved& u : unresolved) stopped.push_back(u.stopped);
  homotopy::TrackerOptions from_middle = final_tracker;
  from_middle.double_double_pass = true;
  from_middle.double_double_resume = true;
  // From a task-space set, a path at infinity may have passed the stop norm in mid-arc, in every member
  // of its orbit, and come back to a finite endpoint: the cognates go on past it, and the tests for
  // infinity (valuation, stall, the large-norm budget) end the ones that diverge.
  if (task_space) from_middle.stop_norm = std::numeric_limits<double>::infinity();
  const CognateRescue rescue = rescue_by_cognates(
      final_stretch, stopped, [&](std::size_t path) { return near.data() + 10 * path; }, solve, solve.tracker, from_middle);
  for (std::size_t u = 0; u < unresolved.size(); ++u) {
    if (homotopy::is_success(rescue.endpoints[u].code)) {
      accept(rescue.endpoints[u], unresolved[u].stopped.path);
    } else {
      count_stopped(unresolved[u].stopped.result, unresolved[u].how);
    }
  }
  summary.cognate_rescued = rescue.rescued;

  // Jumps: both paths of every duplicate are tracked over the final stretch once more with tighter step
  // control (SynthesisOptions::jump_tracker). Where the two now end in different orbits, the one not
  // stored yet is a solution the jump had hidden. Paths that still share an orbit (or meet another
  // path's) stay duplicates; one that does not end finite this time keeps its first result (its orbit
  // stays stored; a second arrival stays a duplicate).
  std::vector<std::size_t> jumped, arrived_twice;  // both paths of every duplicate; the second of each
  for (const DuplicateArrival& d : result.duplicates) {
    jumped.push_back(d.path);
    jumped.push_back(d.other_path);
    arrived_twice.push_back(d.path);
  }
  std::sort(arrived_twice.begin(), arrived_twice.end());
  std::sort(jumped.begin(), jumped.end());
  jumped.erase(std::unique(jumped.begin(), jumped.end()), jumped.end());
  std::vector<homotopy::PathResult> retracked(jumped.size());
  solve.tracker = jump_tracker;
  homotopy::SolveSummary s5 = homotopy::track_paths(
      final_stretch, jumped.size(), start_at(jumped), solve,
      [&](const homotopy::Endpoint& e) { retracked[e.path] = e.result; });
  std::vector<std::size_t> arrivals;  // retracked paths per orbit number
  // A path that still arrives on a stored orbit may be the twin of a near-double pair that it missed:
  // deflated Newton at the task searches next to the point it reached (homotopy/deflated_newton.h).
  auto twin_of = [&](const homotopy::PathResult& r, std::size_t path) {
    const auto root = homotopy::deflated_root_near(system, route.final_stretch.to, {r.x});
    if (!root) return false;
    const homotopy::PathResult refined = member_refiner.refine(root->data(), 0.0);
    return homotopy::is_success(refined.code) && store(refined, path).inserted;
  };
  for (std::size_t i = 0; i < jumped.size(); ++i) {
    const auto& r = retracked[i];
    if (r.code != homotopy::PathCode::success) {
      if (std::binary_search(arrived_twice.begin(), arrived_twice.end(), jumped[i])) ++summary.duplicate_paths;
      continue;
    }
    const std::size_t id = store(r, jumped[i]).orbit;
    if (arrivals.size() <= id) arrivals.resize(id + 1, 0);
    const bool retracked_owner = std::binary_search(jumped.begin(), jumped.end(), orbit_path[id]);
    if (arrivals[id]++ > 0 || !retracked_owner) {
      if (twin_of(r, jumped[i])) {
        ++summary.twins_found;
      } else {
        ++summary.duplicate_paths;
      }
    } else {
      orbit_path[id] = jumped[i];  // the owner may have been the path that jumped
    }
  }
  for (std::size_t j = 0; j < result.linkages.size(); ++j) result.linkages[j].path = orbit_path[linkage_orbit[j]];
  summary.jump_retracked = jumped.size();
  summary.final_careful = task_space ? careful.size() : 0;
  summary.final_retried = retry.size();
  summary.seconds_final = s2q.seconds + s2.seconds + s3.seconds + s4.seconds + s5.seconds + rescue.seconds;
  summary.steps_final = s2q.steps + s2.steps + s3.steps + s4.steps + s5.steps + rescue.steps;
  summary.seconds_final_cognates = rescue.seconds;
  summary.seconds_final_careful = task_space ? s2.seconds : 0;
  summary.seconds_final_retries = s3.seconds + s4.seconds;
  summary.seconds_final_jumps = s5.seconds;
  summary.paths = starts.size();
  summary.finite_nonsingular = finite.size();
  summary.physical = result.linkages.size();
  summary.at_infinity = at_infinity;
  summary.singular = singular;
  summary.failed = failed;
  summary.double_double =
      s1.double_double + double_double_retracks + s2q.double_double + s2.double_double + s3.double_double + s4.double_double +
      s5.double_double + rescue.double_double;
  // The whole call: the passes and what lies between them (the collision scans, the orbit stores).
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace sixbar::synthesis
