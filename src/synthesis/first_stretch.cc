#include "synthesis/first_stretch.h"

#include <algorithm>

#include "homotopy/distinct_endpoints.h"

namespace sixbar::synthesis {
namespace {

using homotopy::Complex;
using homotopy::PathCode;

// Where the paths stand at the middle point: each one's point, whether it arrived, and the code of its
// last retrack (success where it was not retracked).
struct Arrivals {
  std::vector<Complex> near;
  std::vector<std::uint8_t> arrived;
  std::vector<PathCode> code;

  explicit Arrivals(std::size_t paths) : near(mechanism::kNumUnknowns * paths), arrived(paths, 0), code(paths, PathCode::success) {}
  void arrive(std::size_t path, const homotopy::PathResult& r) {
    std::copy(r.x.begin(), r.x.end(), near.begin() + static_cast<std::ptrdiff_t>(mechanism::kNumUnknowns * path));
    arrived[path] = 1;
  }
  std::vector<std::size_t> failed_paths() const {
    std::vector<std::size_t> out;
    for (std::size_t path = 0; path < code.size(); ++path)
      if (!homotopy::is_success(code[path])) out.push_back(path);
    return out;
  }
};

// Every path from its start; those that fail go to `retrack`.
PassCost first_pass(const FirstStretchInput& in, const homotopy::TrackerOptions& tracker, bool lockstep, Arrivals& a,
                    std::vector<std::size_t>& retrack) {
  const homotopy::SolveSummary s = homotopy::track_paths(
      in.homotopy, in.starts.size(),
      [&](std::size_t path, Complex* x) { std::copy(in.starts[path].begin(), in.starts[path].end(), x); },
      with_tracker(in.solve, tracker, lockstep), [&](const homotopy::Endpoint& e) {
        if (!homotopy::is_success(e.result.code)) return retrack.push_back(e.path);
        a.arrive(e.path, e.result);
      });
  return PassCost::of(s);
}

// `paths` from their starts again: each arrives, or is left with the retrack's code.
PassCost retrack_pass(const FirstStretchInput& in, const homotopy::TrackerOptions& tracker,
                      const std::vector<std::size_t>& paths, Arrivals& a) {
  const homotopy::SolveSummary s = homotopy::track_paths(
      in.homotopy, paths.size(),
      [&](std::size_t i, Complex* x) { std::copy(in.starts[paths[i]].begin(), in.starts[paths[i]].end(), x); },
      with_tracker(in.solve, tracker, false), [&](const homotopy::Endpoint& e) {
        const std::size_t path = paths[e.path];
        a.arrived[path] = 0;
        a.code[path] = e.result.code;
        if (homotopy::is_success(e.result.code)) a.arrive(path, e.result);
      });
  return PassCost::of(s);
}

struct MemberPass {
  PassCost cost;
  std::size_t claimed = 0;  // unreached paths whose orbit a member reached, no other path's
};

// Paths that failed even so would lose an orbit at the middle point. The group acts along the whole arc,
// so the other members of the start's orbit reach members of the same orbit at the middle point, along
// other paths in x: they are tracked, and the first to arrive, on an orbit no other path reached, stands
// for it.
MemberPass member_pass(const FirstStretchInput& in, const homotopy::TrackerOptions& tracker,
                       const std::vector<std::size_t>& unreached, Arrivals& a) {
  constexpr int n = mechanism::kNumUnknowns;
  std::vector<Complex> members, orbit_at_start(mechanism::kOrbitValues);
  std::vector<std::size_t> member_path;
  for (const std::size_t path : unreached) {
    if (!in.group.orbit(in.starts[path].data(), orbit_at_start.data())) continue;
    for (int k = 1; k < mechanism::kOrbitSize; ++k) {
      members.insert(members.end(), orbit_at_start.begin() + n * k, orbit_at_start.begin() + n * (k + 1));
      member_path.push_back(path);
    }
  }
  std::vector<std::size_t> claimed;
  const homotopy::SolveSummary s = homotopy::track_paths(
      in.homotopy, member_path.size(),
      [&](std::size_t i, Complex* x) { std::copy_n(members.begin() + static_cast<std::ptrdiff_t>(n * i), n, x); },
      with_tracker(in.solve, tracker, false), [&](const homotopy::Endpoint& e) {
        const std::size_t path = member_path[e.path];
        if (a.arrived[path] || !homotopy::is_success(e.result.code)) return;
        a.arrive(path, e.result);
        claimed.push_back(path);
      });
  // A member that arrived on an orbit another path reached found nothing that was lost.
  const std::vector<std::size_t> colliding =
      homotopy::colliding_paths(n, a.near, a.arrived, &in.group, in.duplicate_tolerance);
  MemberPass out;
  for (const std::size_t path : claimed) {
    if (std::binary_search(colliding.begin(), colliding.end(), path)) {
      a.arrived[path] = 0;
      continue;
    }
    a.code[path] = PathCode::success;
    ++out.claimed;
  }
  out.cost = PassCost::of(s);  // members count as paths, as the jump pass's do
  return out;
}

LostPaths lost_paths(const Arrivals& a) {
  LostPaths lost;
  for (const PathCode code : a.code) {
    if (homotopy::is_success(code)) continue;
    if (code == PathCode::at_infinity) {
      ++lost.at_infinity;
    } else if (code == PathCode::singular) {
      ++lost.singular;
    } else {
      ++lost.failed;
    }
  }
  return lost;
}

}  // namespace

FirstStretch track_first_stretch(const FirstStretchInput& in, const FirstStretchTrackers& trackers) {
  Arrivals a(in.starts.size());
  FirstStretch out;
  std::vector<std::size_t> retrack;
  out.cost += first_pass(in, trackers.first, trackers.lockstep, a, retrack);
  auto colliding = [&] { return homotopy::colliding_paths(10, a.near, a.arrived, &in.group, in.duplicate_tolerance); };
  const homotopy::RetrackRounds rounds = homotopy::retrack_until_distinct(
      10, retrack, a.near, a.arrived, &in.group, in.duplicate_tolerance,
      [&](const std::vector<std::size_t>& paths) { out.cost += retrack_pass(in, trackers.retry, paths, a); });
  out.retracked = rounds.paths;
  // What the retry tracker too ended in one orbit, or failed on: once more with tight steps, since a
  // failure there is a solution at the middle point that no path reaches.
  std::vector<std::size_t> tight = colliding();
  const std::vector<std::size_t> failed = a.failed_paths();
  tight.insert(tight.end(), failed.begin(), failed.end());
  std::sort(tight.begin(), tight.end());
  tight.erase(std::unique(tight.begin(), tight.end()), tight.end());
  if (!tight.empty()) {
    out.cost += retrack_pass(in, trackers.tight, tight, a);
    out.retracked += tight.size();
  }
  if (const std::vector<std::size_t> unreached = a.failed_paths(); !unreached.empty()) {
    const MemberPass members = member_pass(in, trackers.tight, unreached, a);
    out.cost += members.cost;
    out.through_cognates = members.claimed;
  }
  out.colliding = colliding().size();
  out.lost = lost_paths(a);
  for (std::size_t path = 0; path < a.arrived.size(); ++path)
    if (a.arrived[path]) out.arrived.push_back(path);
  out.near = std::move(a.near);
  return out;
}

}  // namespace sixbar::synthesis
