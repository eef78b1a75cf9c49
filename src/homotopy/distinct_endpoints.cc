#include "homotopy/distinct_endpoints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "homotopy/solution_store.h"

namespace sixbar::homotopy {

// Each point gets two keys that are the same for every member of its orbit: the smallest of Re(w . m)
// over the members m, over the orbit's largest coordinate, for two fixed random w. Two paths in one orbit
// have keys within a few tolerances of each other, so after sorting by the first key only neighbours
// within a window of both are compared, by SolutionStore's test against every member: 0.1 s for 250,000
// points of 10 coordinates, against 1.7 s for a SolutionStore lookup of every member.
std::vector<std::size_t> colliding_paths(int n, const std::vector<Complex>& points,
                                         const std::vector<std::uint8_t>& arrived, const GroupAction* group,
                                         double tolerance) {
  const std::size_t dimension = static_cast<std::size_t>(n);
  const int order = group ? group->order() : 1;
  std::vector<Complex> w1(dimension), w2(dimension);
  std::mt19937_64 rng(20261218);
  std::normal_distribution<double> normal;
  double w_norm = 0;
  for (std::size_t k = 0; k < dimension; ++k) {
    w1[k] = Complex(normal(rng), normal(rng));
    w2[k] = Complex(normal(rng), normal(rng));
    w_norm = std::max(w_norm, std::max(std::abs(w1[k]), std::abs(w2[k])));
  }
  std::vector<Complex> orbit(dimension * static_cast<std::size_t>(order));
  // The orbit of a path in `orbit`; its number of members.
  auto members_of = [&](std::size_t path) {
    const Complex* x = points.data() + dimension * path;
    std::copy(x, x + n, orbit.begin());
    return group && group->orbit(x, orbit.data()) ? order : 1;
  };
  struct Keyed {
    double key1, key2;
    std::size_t path;
  };
  std::vector<Keyed> keyed;
  for (std::size_t path = 0; path < arrived.size(); ++path) {
    if (!arrived[path]) continue;
    const int members = members_of(path);
    double scale = 1, key1 = std::numeric_limits<double>::infinity(), key2 = key1;
    for (int m = 0; m < members; ++m) scale = std::max(scale, SolutionStore::scale(orbit.data() + dimension * m, n));
    for (int m = 0; m < members; ++m) {
      Complex dot1 = 0, dot2 = 0;
      for (std::size_t k = 0; k < dimension; ++k) {
        dot1 += w1[k] * orbit[dimension * m + k];
        dot2 += w2[k] * orbit[dimension * m + k];
      }
      key1 = std::min(key1, dot1.real() / scale);
      key2 = std::min(key2, dot2.real() / scale);
    }
    if (std::isfinite(key1) && std::isfinite(key2)) keyed.push_back({key1, key2, path});
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) { return a.key1 < b.key1; });
  // A key moves by at most n |w|_inf times the members' distance over the scale. The group maps amplify
  // a point's error in its other members (by up to 1e5 measured: a member 1e-10 off maps to images 1e-5
  // off), so the window is wide and the test runs both ways: x against the members of y's orbit, and y
  // against those of x's. Paths in one orbit by a jump carry their refinement's error only (1e-13).
  const double window = 1000 * tolerance * w_norm * static_cast<double>(n);
  auto in_orbit_of = [&](std::size_t path, const Complex* y) {
    const int members = members_of(path);
    for (int m = 0; m < members; ++m)
      if (SolutionStore::equal(orbit.data() + dimension * m, y, n, tolerance)) return true;
    return false;
  };
  std::vector<std::size_t> colliding;
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    const std::size_t a = keyed[i].path;
    for (std::size_t j = i + 1; j < keyed.size() && keyed[j].key1 - keyed[i].key1 <= window; ++j) {
      if (std::abs(keyed[j].key2 - keyed[i].key2) > window) continue;
      const std::size_t b = keyed[j].path;
      if (in_orbit_of(a, points.data() + dimension * b) || in_orbit_of(b, points.data() + dimension * a)) {
        colliding.push_back(a);
        colliding.push_back(b);
      }
    }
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
