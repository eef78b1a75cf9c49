#include "homotopy/batch_lu.h"

#include <gtest/gtest.h>

#include <complex>
#include <cstring>
#include <random>
#include <vector>

#include "homotopy/linear_solver.h"

namespace sixbar::homotopy {
namespace {

using C = std::complex<double>;

bool same_bits(C a, C b) { return std::memcmp(&a, &b, sizeof(C)) == 0; }

std::vector<C> random_matrix(std::mt19937_64& rng, int n) {
  std::normal_distribution<double> g;
  std::vector<C> a(static_cast<std::size_t>(n) * n);
  for (auto& z : a) z = C(g(rng), g(rng));
  return a;
}

// Every lane's solution is DenseLU's, bit for bit, whatever the other lanes hold; lanes left out of a
// factorization and lanes whose matrix is singular fail alone.
TEST(BatchLU, EveryLaneIsDenseLUBitForBit) {
  std::mt19937_64 rng(7);
  for (int n : {1, 3, 10, 13}) {
    BatchLU batch(n);
    DenseLU<C> dense(n);
    for (int round = 0; round < 50; ++round) {
      std::vector<std::vector<C>> a(4);
      for (int l = 0; l < 4; ++l) {
        a[l] = random_matrix(rng, n);
        batch.load(l, a[l].data());
      }
      const unsigned lanes = round % 5 == 4 ? 0b1011u : 0b1111u;  // now and then lane 2 sits out
      if (n > 1 && round % 7 == 3) {  // a singular matrix in lane 1: its second column is zero
        for (int i = 0; i < n; ++i) a[1][i + n] = 0.0;
        batch.load(1, a[1].data());
      }
      const unsigned ok = batch.factor(lanes);
      for (int l = 0; l < 4; ++l) {
        if (!(lanes & (1u << l))) {
          EXPECT_FALSE(ok & (1u << l));
          continue;
        }
        const bool dense_ok = dense.factor(a[l].data());
        ASSERT_EQ(dense_ok, (ok & (1u << l)) != 0) << "n " << n << " round " << round << " lane " << l;
        if (!dense_ok) continue;
        std::vector<C> b = random_matrix(rng, n);
        b.resize(n);
        std::vector<C> b_dense = b;
        std::vector<ComplexLanes<4>> b_lanes(n, ComplexLanes<4>(C(1e300, -1e300)));  // other lanes: junk
        for (int i = 0; i < n; ++i) b_lanes[i].set_lane(l, b[i]);
        batch.solve(b_lanes.data());
        dense.solve(b_dense.data());
        for (int i = 0; i < n; ++i)
          ASSERT_TRUE(same_bits(b_lanes[i].lane(l), b_dense[i]))
              << "n " << n << " lane " << l << " i " << i << ": " << b_lanes[i].lane(l) << " vs " << b_dense[i];
      }
    }
  }
}

}  // namespace
}  // namespace sixbar::homotopy
