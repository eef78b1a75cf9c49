#include "homotopy/distinct_endpoints.h"

#include <gtest/gtest.h>

namespace sixbar::homotopy {
namespace {

// x -> -x on C^2: an orbit of two points.
class Negation : public GroupAction {
 public:
  int order() const override { return 2; }
  int num_variables() const override { return 2; }
  bool orbit(const Complex* x, Complex* out) const override {
    for (int k = 0; k < 2; ++k) out[k] = x[k], out[2 + k] = -x[k];
    return true;
  }
};

std::vector<Complex> rows(const std::vector<std::vector<Complex>>& points) {
  std::vector<Complex> out;
  for (const auto& p : points) out.insert(out.end(), p.begin(), p.end());
  return out;
}

TEST(DistinctEndpoints, CollisionsAreFoundThroughTheOrbitAndOnlyAmongArrivedPaths) {
  const Negation group;
  const std::vector<Complex> points = rows({{1.0, 2.0}, {3.0, 4.0}, {-1.0, -2.0 + 1e-12}, {3.0, 4.0}, {5.0, 6.0}});
  const std::vector<std::uint8_t> arrived = {1, 1, 1, 0, 1};  // path 3 holds no endpoint
  EXPECT_EQ(colliding_paths(2, points, arrived, &group, 1e-8), (std::vector<std::size_t>{0, 2}));
  EXPECT_TRUE(colliding_paths(2, points, arrived, nullptr, 1e-8).empty());  // no group: -x is another point
}

// Five paths whose careful endpoints are `truth`. Tracked loosely, path 0 jumped onto path 1's track and
// path 1 onto path 2's, path 4 failed: only 1 and 2 collide at first, and path 0 shows only once path 1 is
// back on its own point.
TEST(DistinctEndpoints, AChainOfJumpsIsUndoneRoundByRound) {
  const std::vector<std::vector<Complex>> truth = {{1.0, 0.0}, {2.0, 0.0}, {3.0, 0.0}, {4.0, 0.0}, {5.0, 0.0}};
  std::vector<Complex> points = rows({truth[1], truth[2], truth[2], truth[3], {0.0, 0.0}});
  std::vector<std::uint8_t> arrived = {1, 1, 1, 1, 0};
  std::vector<std::vector<std::size_t>> rounds;
  const RetrackRounds done = retrack_until_distinct(
      2, {4}, points, arrived, nullptr, 1e-8, [&](const std::vector<std::size_t>& paths) {
        rounds.push_back(paths);
        for (std::size_t p : paths) {
          std::copy(truth[p].begin(), truth[p].end(), points.begin() + static_cast<std::ptrdiff_t>(2 * p));
          arrived[p] = 1;
        }
      });
  ASSERT_EQ(rounds.size(), 2u);
  EXPECT_EQ(rounds[0], (std::vector<std::size_t>{1, 2, 4}));
  EXPECT_EQ(rounds[1], (std::vector<std::size_t>{0}));
  EXPECT_EQ(done.rounds, 2);
  EXPECT_EQ(done.paths, 4u);
  EXPECT_EQ(points, rows(truth));
  EXPECT_TRUE(colliding_paths(2, points, arrived, nullptr, 1e-8).empty());
}

// Two paths the careful tracker too ends on one point are retracked once, and the rounds end.
TEST(DistinctEndpoints, PathsThatStillCollideAfterTheirRetrackAreLeft) {
  std::vector<Complex> points = rows({{1.0, 1.0}, {1.0, 1.0}, {2.0, 2.0}});
  std::vector<std::uint8_t> arrived = {1, 1, 1};
  int calls = 0;
  const RetrackRounds done =
      retrack_until_distinct(2, {}, points, arrived, nullptr, 1e-8, [&](const std::vector<std::size_t>& paths) {
        ++calls;
        EXPECT_EQ(paths, (std::vector<std::size_t>{0, 1}));
      });
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(done.rounds, 1);
  EXPECT_EQ(colliding_paths(2, points, arrived, nullptr, 1e-8), (std::vector<std::size_t>{0, 1}));
}

}  // namespace
}  // namespace sixbar::homotopy
