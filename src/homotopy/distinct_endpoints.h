#pragma once
// Endpoints at a generic target are distinct, and distinct modulo a group action too when one path per
// orbit is tracked: a path that jumped lands on another path's point, or on a member of its orbit. That is
// what lets a stretch to a generic target be tracked with loose step control (synthesis' first stretch):
// the collisions show every jump, and the paths involved are tracked again with a careful tracker. One
// round is not always enough. In a chain (A jumped onto B's track, B onto C's) only A and C collide; A,
// retracked, lands where B sits, and B is retracked in the next round.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "homotopy/group_action.h"
#include "homotopy/system.h"

namespace sixbar::homotopy {

// The paths whose endpoints share a point or an orbit with another's, both paths of each collision, each
// once, in increasing order. `points` holds n values a path; paths with arrived[path] == 0 have none.
// group may be null (no orbits); tolerance is SolutionStore's.
std::vector<std::size_t> colliding_paths(int n, const std::vector<Complex>& points,
                                         const std::vector<std::uint8_t>& arrived, const GroupAction* group,
                                         double tolerance);

struct RetrackRounds {
  std::size_t paths = 0;  // paths retracked, over all rounds
  int rounds = 0;
};

// Retracks, round by round, the paths in `retrack` (failures, say) and every path found colliding, until no
// two endpoints collide or every colliding path has been retracked once (a path is retracked at most once:
// the careful tracker's endpoint is taken as its own). `track(paths)` tracks those paths again, writing
// each new endpoint into `points` and arrived[path] (0 where it failed).
RetrackRounds retrack_until_distinct(int n, std::vector<std::size_t> retrack, std::vector<Complex>& points,
                                     std::vector<std::uint8_t>& arrived, const GroupAction* group, double tolerance,
                                     const std::function<void(const std::vector<std::size_t>&)>& track);

}  // namespace sixbar::homotopy
