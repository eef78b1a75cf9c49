#include "synthesis/final_stretch.h"

#include <algorithm>
#include <cmath>

#include "homotopy/deflated_newton.h"
#include "mechanism/symmetry.h"

namespace sixbar::synthesis {
namespace {

using homotopy::Complex;
using homotopy::PathCode;

// Paths `paths` of the final stretch from their middle points.
homotopy::StartSolutionFn from_middle(const FinalStretchInput& in, const std::vector<std::size_t>& paths) {
  return [&in, &paths](std::size_t i, Complex* x) {
    const auto from = in.near.begin() + static_cast<std::ptrdiff_t>(mechanism::kNumUnknowns * paths[i]);
    std::copy_n(from, mechanism::kNumUnknowns, x);
  };
}

double norm_of(const std::vector<Complex>& x) {
  double n = 0;
  for (const auto& v : x) n = std::max(n, std::abs(v));
  return n;
}

Stopped classify(const FinalStretchInput& in, const homotopy::PathResult& r) {
  if (r.code == PathCode::at_infinity || norm_of(r.x) > in.final_tracker.divergence.stop_norm) return Stopped::diverged;
  if (r.code == PathCode::singular) return Stopped::singular_point;
  if (norm_of(r.x) > in.final_tracker.divergence.large_norm) return Stopped::diverged;  // out of steps, growing
  return Stopped::short_of_task;
}

// A path that stopped for good: without an endgame, one that stops close to t = 0 meets a singular endpoint.
void count(const FinalStretchInput& in, const homotopy::PathResult& r, Stopped how, LostPaths& lost) {
  switch (how) {
    case Stopped::diverged: ++lost.at_infinity; break;
    case Stopped::singular_point: ++lost.singular; break;
    case Stopped::short_of_task: std::abs(r.t) < 1e-3 * in.final_stretch ? ++lost.singular : ++lost.failed; break;
  }
}

void add(ShortOfTask& to, std::size_t path, const homotopy::PathResult& r) {
  to.paths.push_back(path);
  to.x.insert(to.x.end(), r.x.begin(), r.x.end());
  to.t.push_back(r.t);
}

}  // namespace

QuickPass quick_pass(const FinalStretchInput& in, const homotopy::TrackerOptions& tracker, bool lockstep,
                     const std::vector<std::size_t>& paths, FiniteOrbits& orbits) {
  QuickPass out;
  const homotopy::SolveSummary s = homotopy::track_paths(
      in.homotopy, paths.size(), from_middle(in, paths), with_tracker(in.solve, tracker, lockstep),
      [&](const homotopy::Endpoint& e) {
        const auto& r = e.result;
        if (r.code == PathCode::success) return orbits.accept(r, paths[e.path]);
        if (classify(in, r) == Stopped::short_of_task) return add(out.short_of_task, paths[e.path], r);
        out.careful.push_back(paths[e.path]);
      });
  std::sort(out.careful.begin(), out.careful.end());
  out.cost = PassCost::of(s);
  return out;
}

CarefulPass careful_pass(const FinalStretchInput& in, const homotopy::TrackerOptions& tracker,
                         const std::vector<std::size_t>& paths, FiniteOrbits& orbits) {
  CarefulPass out;
  const homotopy::SolveSummary s = homotopy::track_paths(
      in.homotopy, paths.size(), from_middle(in, paths), with_tracker(in.solve, tracker, false),
      [&](const homotopy::Endpoint& e) {
        const auto& r = e.result;
        const std::size_t path = paths[e.path];
        if (r.code == PathCode::success) return orbits.accept(r, path);
        const Stopped how = classify(in, r);
        if (how == Stopped::short_of_task) return add(out.short_of_task, path, r);
        if (how == Stopped::diverged && !in.task_space) return count(in, r, how, out.lost);
        out.unresolved.push_back({{path, r}, how});
      });
  out.cost = PassCost::of(s);
  return out;
}

RetryPass retry_pass(const FinalStretchInput& in, const homotopy::TrackerOptions& tracker, const ShortOfTask& stopped,
                     FiniteOrbits& orbits) {
  RetryPass out;
  homotopy::SolveOptions resume = with_tracker(in.solve, tracker, false);
  resume.start_time = [&](std::size_t i) { return stopped.t[i]; };
  std::vector<std::size_t> again;  // indices into stopped
  std::vector<homotopy::PathResult> resumed(stopped.paths.size());
  const homotopy::SolveSummary s_resumed = homotopy::track_paths(
      in.homotopy, stopped.paths.size(),
      [&](std::size_t i, Complex* x) {
        std::copy_n(stopped.x.begin() + static_cast<std::ptrdiff_t>(mechanism::kNumUnknowns * i),
                    mechanism::kNumUnknowns, x);
      },
      resume, [&](const homotopy::Endpoint& e) {
        if (e.result.code == PathCode::success) return orbits.accept(e.result, stopped.paths[e.path]);
        resumed[e.path] = e.result;
        again.push_back(e.path);
      });
  // A path that does not end finite from where it stopped is retracked once more over the whole stretch.
  std::vector<std::size_t> again_paths(again.size());
  for (std::size_t k = 0; k < again.size(); ++k) again_paths[k] = stopped.paths[again[k]];
  const homotopy::SolveSummary s_whole = homotopy::track_paths(
      in.homotopy, again.size(), from_middle(in, again_paths), with_tracker(in.solve, tracker, false),
      [&](const homotopy::Endpoint& e) {
        if (e.result.code == PathCode::success) return orbits.accept(e.result, again_paths[e.path]);
        const auto& r = resumed[again[e.path]];  // the resumed attempt got further
        const Stopped how = classify(in, r);
        if (how == Stopped::diverged && !in.task_space) return count(in, r, how, out.lost);
        out.unresolved.push_back({{again_paths[e.path], r}, how});
      });
  out.cost = PassCost::of(s_resumed);
  out.cost += PassCost::of(s_whole);
  return out;
}

CognatePass cognate_pass(const FinalStretchInput& in, const homotopy::TrackerOptions& at_task,
                         const homotopy::TrackerOptions& from_middle, std::vector<Unresolved> unresolved,
                         FiniteOrbits& orbits) {
  std::sort(unresolved.begin(), unresolved.end(),
            [](const Unresolved& a, const Unresolved& b) { return a.stopped.path < b.stopped.path; });
  std::vector<StoppedPath> stopped;
  stopped.reserve(unresolved.size());
  for (const Unresolved& u : unresolved) stopped.push_back(u.stopped);
  const CognateRescue rescue = rescue_by_cognates(
      in.homotopy, stopped, [&](std::size_t path) { return in.near.data() + mechanism::kNumUnknowns * path; },
      with_tracker(in.solve, at_task, false), at_task, from_middle);
  CognatePass out;
  for (std::size_t u = 0; u < unresolved.size(); ++u) {
    if (homotopy::is_success(rescue.endpoints[u].code)) {
      orbits.accept(rescue.endpoints[u], unresolved[u].stopped.path);
    } else {
      out.unresolved.push_back(unresolved[u]);
    }
  }
  out.rescued = rescue.rescued;
  out.cost = {rescue.seconds, rescue.steps, rescue.double_double};
  return out;
}

LostRetrack lost_retrack(const FinalStretchInput& in, const homotopy::TrackerOptions& tracker,
                         const std::vector<Unresolved>& unresolved, FiniteOrbits& orbits) {
  LostRetrack out;
  std::vector<std::size_t> paths;
  std::vector<const Unresolved*> retracked;
  for (const Unresolved& u : unresolved) {
    if (u.how == Stopped::diverged) {
      count(in, u.stopped.result, u.how, out.lost);
      continue;
    }
    paths.push_back(u.stopped.path);
    retracked.push_back(&u);
  }
  const homotopy::SolveSummary s = homotopy::track_paths(
      in.homotopy, paths.size(), from_middle(in, paths), with_tracker(in.solve, tracker, false),
      [&](const homotopy::Endpoint& e) {
        if (e.result.code == PathCode::success && orbits.store(e.result, paths[e.path]).inserted) {
          ++out.rescued;
          return;
        }
        const Unresolved& u = *retracked[e.path];
        count(in, u.stopped.result, u.how, out.lost);
      });
  out.retracked = paths.size();
  out.cost = PassCost::of(s);
  return out;
}

namespace {

// Paths that still share an orbit after their retrack: the other five members of each one's orbit at the
// middle point are tracked too. The group acts along the whole arc, so the members of a path that jumped
// need not jump with it, and one that ends in an orbit not stored is a solution the jump hid. Returns the
// orbits so found (each resolves one duplicate).
std::size_t track_members(const FinalStretchInput& in, const homotopy::TrackerOptions& tracker,
                          const std::vector<std::size_t>& sharing, FiniteOrbits& orbits, PassCost& cost) {
  const mechanism::StephensonGroupAction group;
  std::vector<Complex> starts, orbit(mechanism::kOrbitValues);
  std::vector<std::size_t> owner;
  for (const std::size_t path : sharing) {
    if (!group.orbit(in.near.data() + mechanism::kNumUnknowns * path, orbit.data())) continue;
    for (int k = 1; k < mechanism::kOrbitSize; ++k) {
      starts.insert(starts.end(), orbit.begin() + mechanism::kNumUnknowns * k,
                    orbit.begin() + mechanism::kNumUnknowns * (k + 1));
      owner.push_back(path);
    }
  }
  std::size_t found = 0;
  const homotopy::SolveSummary s = homotopy::track_paths(
      in.homotopy, owner.size(),
      [&](std::size_t i, Complex* x) {
        std::copy_n(starts.begin() + static_cast<std::ptrdiff_t>(mechanism::kNumUnknowns * i), mechanism::kNumUnknowns, x);
      },
      with_tracker(in.solve, tracker, false), [&](const homotopy::Endpoint& e) {
        if (e.result.code == PathCode::success && orbits.store(e.result, owner[e.path]).inserted) ++found;
      });
  cost += PassCost::of(s);
  return found;
}

}  // namespace

JumpPass jump_pass(const FinalStretchInput& in, const homotopy::TrackerOptions& tracker, FiniteOrbits& orbits) {
  std::vector<std::size_t> jumped, arrived_twice;  // both paths of every duplicate; the second of each
  for (const DuplicateArrival& d : orbits.duplicates()) {
    jumped.push_back(d.path);
    jumped.push_back(d.other_path);
    arrived_twice.push_back(d.path);
  }
  std::sort(arrived_twice.begin(), arrived_twice.end());
  std::sort(jumped.begin(), jumped.end());
  jumped.erase(std::unique(jumped.begin(), jumped.end()), jumped.end());
  std::vector<homotopy::PathResult> retracked(jumped.size());
  const homotopy::SolveSummary s = homotopy::track_paths(
      in.homotopy, jumped.size(), from_middle(in, jumped), with_tracker(in.solve, tracker, false),
      [&](const homotopy::Endpoint& e) { retracked[e.path] = e.result; });
  JumpPass out;
  std::vector<std::size_t> arrivals;  // retracked paths per orbit number
  std::vector<std::size_t> sharing;   // both paths of each duplicate that the retrack left
  // A path that still arrives on a stored orbit may be the twin of a near-double pair that it missed:
  // deflated Newton at the task searches next to the point it reached.
  auto twin_of = [&](const homotopy::PathResult& r, std::size_t path) {
    const auto root = homotopy::deflated_root_near(in.system, in.task_parameters, {r.x});
    if (!root) return false;
    const homotopy::PathResult refined = orbits.refine_at_task(root->data());
    return homotopy::is_success(refined.code) && orbits.store(refined, path).inserted;
  };
  for (std::size_t i = 0; i < jumped.size(); ++i) {
    const auto& r = retracked[i];
    if (r.code != PathCode::success) {
      if (std::binary_search(arrived_twice.begin(), arrived_twice.end(), jumped[i])) {
        ++out.duplicate_paths;
        sharing.push_back(jumped[i]);
      }
      continue;
    }
    const std::size_t id = orbits.store(r, jumped[i]).orbit;
    if (arrivals.size() <= id) arrivals.resize(id + 1, 0);
    const bool retracked_owner = std::binary_search(jumped.begin(), jumped.end(), orbits.owner(id));
    if (arrivals[id]++ > 0 || !retracked_owner) {
      if (twin_of(r, jumped[i])) {
        ++out.twins_found;
      } else {
        ++out.duplicate_paths;
        sharing.push_back(jumped[i]);
        sharing.push_back(orbits.owner(id));
      }
    } else {
      orbits.set_owner(id, jumped[i]);  // the owner may have been the path that jumped
    }
  }
  out.retracked = jumped.size();
  out.cost = PassCost::of(s);
  std::sort(sharing.begin(), sharing.end());
  sharing.erase(std::unique(sharing.begin(), sharing.end()), sharing.end());
  out.members_tracked = (mechanism::kOrbitSize - 1) * sharing.size();
  out.found_through_members = std::min(out.duplicate_paths, track_members(in, tracker, sharing, orbits, out.cost));
  out.duplicate_paths -= out.found_through_members;
  return out;
}

}  // namespace sixbar::synthesis
