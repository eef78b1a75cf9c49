#include "homotopy/lane_group.h"

#include <gtest/gtest.h>

#include <complex>
#include <random>
#include <stdexcept>
#include <vector>

namespace sixbar::homotopy {
namespace {

using C = std::complex<double>;

std::vector<C> random_vector(std::uint64_t seed, std::size_t size) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<C> v(size);
  for (auto& z : v) z = C(g(rng), g(rng));
  return v;
}

// Lanes doing different amounts of work (a different number of factorizations, one to three solves
// after each, idle rounds between them) get DenseLU's solutions, bit for bit; a round where every lane
// is idle goes to all_idle.
TEST(LaneGroup, LanesOutOfStepGetTheirOwnSolutions) {
  const int n = 6;
  LaneGroup group(n);
  std::vector<std::unique_ptr<LinearSolver>> solvers;
  for (int l = 0; l < LaneGroup::kLanes; ++l) solvers.push_back(group.solver(l));
  std::vector<std::vector<C>> got(LaneGroup::kLanes), expected(LaneGroup::kLanes);
  int all_idle = 0;
  group.run(
      [&](int lane) {
        group.idle(lane);  // every lane at once: one all_idle round
        for (int r = 0; r < 3 + 2 * lane; ++r) {
          const std::uint64_t seed = 100 * lane + r;
          const std::vector<C> a = random_vector(seed, n * n);
          ASSERT_TRUE(solvers[lane]->factor(a.data()));
          DenseLU<C> dense(n);
          ASSERT_TRUE(dense.factor(a.data()));
          for (int s = 0; s <= (r + lane) % 3; ++s) {
            std::vector<C> b = random_vector(seed * 7 + s, n), b_dense = b;
            solvers[lane]->solve(b.data());
            dense.solve(b_dense.data());
            got[lane].insert(got[lane].end(), b.begin(), b.end());
            expected[lane].insert(expected[lane].end(), b_dense.begin(), b_dense.end());
          }
          if ((r + lane) % 2 == 0) group.idle(lane);
        }
      },
      [&] { ++all_idle; });
  EXPECT_GE(all_idle, 1);
  for (int l = 0; l < LaneGroup::kLanes; ++l) {
    ASSERT_FALSE(got[l].empty());
    EXPECT_EQ(got[l], expected[l]) << "lane " << l;  // bitwise
  }
}

// A singular matrix fails in its own lane only; an exception in one lane is rethrown by run() after the
// other lanes have finished their work.
TEST(LaneGroup, FailuresStayInTheirLane) {
  const int n = 3;
  LaneGroup group(n);
  std::vector<std::unique_ptr<LinearSolver>> solvers;
  for (int l = 0; l < LaneGroup::kLanes; ++l) solvers.push_back(group.solver(l));
  std::vector<int> factored(LaneGroup::kLanes, -1);
  std::vector<int> finished(LaneGroup::kLanes, 0);
  EXPECT_THROW(group.run(
                   [&](int lane) {
                     std::vector<C> a = random_vector(lane + 1, n * n);
                     if (lane == 1)
                       for (int i = 0; i < n; ++i) a[i + n] = 0.0;  // a zero column
                     factored[lane] = solvers[lane]->factor(a.data()) ? 1 : 0;
                     if (lane == 2) throw std::runtime_error("lane 2");
                     for (int r = 0; r < 3; ++r) solvers[lane]->factor(a.data());
                     finished[lane] = 1;
                   },
                   [] {}),
               std::runtime_error);
  EXPECT_EQ(factored, (std::vector<int>{1, 0, 1, 1}));
  EXPECT_EQ(finished, (std::vector<int>{1, 1, 0, 1}));
}

}  // namespace
}  // namespace sixbar::homotopy
