#include "support/validation/fourbar_cognates.h"

#include <random>

#include <gtest/gtest.h>

#include "homotopy/solution_store.h"
#include "nine_point_test_support.h"

namespace sixbar::validation {
namespace {

constexpr int n = kNinePointUnknowns;

double distance(const Complex* u, const Complex* w, int size) {
  double d = 0;
  for (int k = 0; k < size; ++k) d = std::max(d, std::abs(u[k] - w[k]));
  return d;
}

// Every one of the six maps takes a solution to a solution of the same problem: at random complex start
// pairs (the general problem) and at real four-bars (where the images are the Roberts cognates).
TEST(NinePointOrbit, EveryMemberSolvesTheSameProblem) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const bool real = trial % 2 == 1;
    const auto planted = testing::planted_four_bar(rng);
    const NinePointStartPair start = random_nine_point_start_pair(static_cast<std::uint64_t>(100 + trial));
    const Complex* x = real ? planted.x.data() : start.x.data();
    const Complex* p = real ? planted.parameters.data() : start.parameters.data();
    std::vector<Complex> orbit(6 * n);
    ASSERT_TRUE(nine_point_orbit(x, p, orbit.data()));
    EXPECT_EQ(distance(orbit.data(), x, n), 0.0);  // member 0 is x itself
    for (int k = 0; k < 6; ++k) {
      const Complex* member = orbit.data() + k * n;
      EXPECT_LT(relative_residual(member, p), 1e-11) << "trial " << trial << " member " << k;
      EXPECT_LT(relative_residual_eliminated(member, p), 1e-10) << "trial " << trial << " member " << k;
      // The members are six different points (the action is free).
      for (int l = 0; l < k; ++l) EXPECT_GT(distance(member, orbit.data() + l * n, n), 1e-6) << k << " vs " << l;
    }
  }
}

// The cognates of a real four-bar are real four-bars: each barred unknown stays the conjugate of its
// partner, so every image is a physical linkage through the same nine points.
TEST(NinePointOrbit, CognatesOfARealFourBarAreReal) {
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 5; ++trial) {
    const auto planted = testing::planted_four_bar(rng);
    std::vector<Complex> orbit(6 * n);
    ASSERT_TRUE(nine_point_orbit(planted.x.data(), planted.parameters.data(), orbit.data()));
    for (int k = 0; k < 6; ++k) {
      const Complex* m = orbit.data() + k * n;
      for (int d = 0; d < 4; ++d) EXPECT_LT(std::abs(m[4 + d] - std::conj(m[d])), 1e-10) << k << "," << d;
      for (int j = 1; j <= kNinePointPositions; ++j) {
        // gammab = conj(gamma) and |theta| = 1: the coupler of the cognate turns, it does not stretch.
        EXPECT_LT(std::abs(m[index_gammab(j)] - std::conj(m[index_gamma(j)])), 1e-10);
        EXPECT_NEAR(std::abs(1.0 + m[index_gamma(j)]), 1.0, 1e-10);
      }
    }
  }
}

// The orbit is closed: the orbit of each member is the same six points, and rho^3 = sigma^2 = identity.
TEST(NinePointOrbit, IsAGroupOrbitOfOrderSix) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const NinePointStartPair s = random_nine_point_start_pair(seed);
    const Complex* p = s.parameters.data();
    std::vector<Complex> orbit(6 * n), other(6 * n);
    ASSERT_TRUE(nine_point_orbit(s.x.data(), p, orbit.data()));
    homotopy::SolutionStore members(n, 1e-8);
    for (int k = 0; k < 6; ++k) EXPECT_TRUE(members.insert(orbit.data() + k * n).second);
    for (int k = 0; k < 6; ++k) {
      ASSERT_TRUE(nine_point_orbit(orbit.data() + k * n, p, other.data()));
      for (int l = 0; l < 6; ++l)
        EXPECT_NE(members.find(other.data() + l * n), homotopy::SolutionStore::npos) << "member " << k << " image " << l;
    }
    // rho applied to rho^2 x is x again; sigma of sigma x is x.
    ASSERT_TRUE(nine_point_orbit(orbit.data() + 2 * n, p, other.data()));
    EXPECT_LT(distance(other.data() + n, s.x.data(), n), 1e-9);
    ASSERT_TRUE(nine_point_orbit(orbit.data() + 3 * n, p, other.data()));
    EXPECT_LT(distance(other.data() + 3 * n, s.x.data(), n), 1e-14);
  }
}

// The group actions used by monodromy agree with the orbit above: on the eliminated form the dyad part of
// all six members, on the standard form the swap.
TEST(NinePointGroupActions, AgreeWithTheOrbitAndMapSolutionsToSolutions) {
  const CognateGroupAction cognates;
  const DyadSwapAction swap;
  EXPECT_EQ(cognates.order(), 6);
  EXPECT_EQ(cognates.num_variables(), 8);
  EXPECT_EQ(swap.order(), 2);
  EXPECT_EQ(swap.num_variables(), 24);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const NinePointStartPair s = random_nine_point_start_pair(seed);
    std::vector<Complex> orbit(6 * n), dyads(6 * kDyadUnknowns), swapped(2 * n);
    ASSERT_TRUE(nine_point_orbit(s.x.data(), s.parameters.data(), orbit.data()));
    ASSERT_TRUE(cognates.orbit(s.x.data(), dyads.data()));
    for (int k = 0; k < 6; ++k) {
      const Complex* member = dyads.data() + k * kDyadUnknowns;
      EXPECT_LT(distance(member, orbit.data() + k * n, kDyadUnknowns), 1e-12) << k;
      EXPECT_LT(relative_residual_eliminated(member, s.parameters.data()), 1e-10) << k;
    }
    ASSERT_TRUE(swap.orbit(s.x.data(), swapped.data()));
    EXPECT_LT(distance(swapped.data() + n, orbit.data() + 3 * n, n), 1e-15);
    EXPECT_LT(relative_residual(swapped.data() + n, s.parameters.data()), 1e-13);
  }
}

TEST(NinePointGroupActions, UndefinedWhereTheDyadsCoincide) {
  const CognateGroupAction cognates;
  std::vector<Complex> x(kDyadUnknowns, Complex(0.4, 0.1)), out(6 * kDyadUnknowns);
  x[kA] = 1.0;
  x[kB] = 2.0;  // x = y in both halves
  EXPECT_FALSE(cognates.orbit(x.data(), out.data()));
  EXPECT_EQ(out[0], x[0]);
  Complex image[kDyadUnknowns];
  EXPECT_FALSE(roberts_cognate(x.data(), image));
}

}  // namespace
}  // namespace sixbar::validation
