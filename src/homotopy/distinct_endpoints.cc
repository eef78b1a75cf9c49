#include "homotopy/distinct_endpoints.h"

#include <algorithm>

#include "homotopy/solution_store.h"

namespace sixbar::homotopy {

std::vector<std::size_t> colliding_paths(int n, const std::vector<Complex>& points,
                                         const std::vector<std::uint8_t>& arrived, const GroupAction* group,
                                         double tolerance) {
  const std::size_t dimension = static_cast<std::size_t>(n);
  const int order = group ? group->order() : 1;
  SolutionStore store(n, tolerance);
  std::vector<std::size_t> owner;  // path of each stored point
  std::vector<Complex> orbit(dimension * static_cast<std::size_t>(order));
  std::vector<std::size_t> colliding;
  for (std::size_t path = 0; path < arrived.size(); ++path) {
    if (!arrived[path]) continue;
    const Complex* x = points.data() + dimension * path;
    std::copy(x, x + n, orbit.begin());
    const int members = group && group->orbit(x, orbit.data()) ? order : 1;
    std::size_t index = SolutionStore::npos;
    for (int k = 0; k < members && index == SolutionStore::npos; ++k)
      index = store.find(orbit.data() + dimension * static_cast<std::size_t>(k));
    if (index == SolutionStore::npos) {
      store.insert(x);
      owner.push_back(path);
      continue;
    }
    colliding.push_back(path);
    colliding.push_back(owner[index]);
  }
  std::sort(colliding.begin(), colliding.end());
  colliding.erase(std::unique(colliding.begin(), colliding.end()), colliding.end());
  return colliding;
}

RetrackRounds retrack_until_distinct(int n, std::vector<std::size_t> retrack, std::vector<Complex>& points,
                                     std::vector<std::uint8_t>& arrived, const GroupAction* group, double tolerance,
                                     const std::function<void(const std::vector<std::size_t>&)>& track) {
  RetrackRounds rounds;
  std::vector<std::uint8_t> retracked(arrived.size(), 0);
  for (;;) {
    for (std::size_t path : colliding_paths(n, points, arrived, group, tolerance))
      if (!retracked[path]) retrack.push_back(path);
    std::sort(retrack.begin(), retrack.end());
    retrack.erase(std::unique(retrack.begin(), retrack.end()), retrack.end());
    if (retrack.empty()) return rounds;
    track(retrack);
    for (std::size_t path : retrack) retracked[path] = 1;
    rounds.paths += retrack.size();
    ++rounds.rounds;
    retrack.clear();
  }
}

}  // namespace sixbar::homotopy
