#include "homotopy/solution_store.h"

#include <random>

#include <gtest/gtest.h>

namespace sixbar::homotopy {
namespace {

TEST(SolutionStore, PerturbedCopiesAreFoundAndDistinctPointsAreNot) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  const int n = 10;
  SolutionStore store(n, 1e-8);
  std::vector<std::vector<Complex>> points(20000, std::vector<Complex>(n));
  for (auto& x : points) {
    double scale = std::exp(3 * g(rng));  // magnitudes from 1e-4 to 1e4
    for (auto& v : x) v = scale * Complex(g(rng), g(rng));
    EXPECT_TRUE(store.insert(x.data()).second);
  }
  EXPECT_EQ(store.size(), points.size());
  for (std::size_t i = 0; i < points.size(); i += 7) {
    auto y = points[i];
    double s = 1;
    for (const auto& v : y) s = std::max(s, std::abs(v));
    for (auto& v : y) v += 3e-9 * s * Complex(g(rng), g(rng)) / 3.0;  // within tolerance
    auto [index, inserted] = store.insert(y.data());
    EXPECT_FALSE(inserted);
    EXPECT_EQ(index, i);
    for (auto& v : y) v += 1e-6 * s;  // far outside
    EXPECT_EQ(store.find(y.data()), SolutionStore::npos);
  }
}

TEST(SolutionStore, NonFinitePointsAreNeverFound) {
  SolutionStore store(2);
  Complex nan(std::numeric_limits<double>::quiet_NaN(), 0);
  Complex x[2] = {nan, 1.0};
  EXPECT_EQ(store.find(x), SolutionStore::npos);
}

}  // namespace
}  // namespace sixbar::homotopy
