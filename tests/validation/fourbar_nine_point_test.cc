#include "support/validation/fourbar_nine_point.h"

#include <random>

#include <gtest/gtest.h>

#include "nine_point_test_support.h"

namespace sixbar::validation {
namespace {

using homotopy::DD;

const NinePointSystem kStandard;
const NinePointEliminatedSystem kEliminated;

TEST(NinePointSystem, Shape) {
  EXPECT_EQ(kStandard.num_variables(), 24);
  EXPECT_EQ(kStandard.num_parameters(), 16);
  std::vector<int> degrees(24, 3);
  for (int i = 16; i < 24; ++i) degrees[static_cast<std::size_t>(i)] = 2;
  EXPECT_EQ(kStandard.degrees(), degrees);
  EXPECT_EQ(kEliminated.num_variables(), 8);
  EXPECT_EQ(kEliminated.num_parameters(), 16);
  EXPECT_EQ(kEliminated.degrees(), std::vector<int>(8, 7));
}

// A real four-bar in nine of its positions is a physical solution of both forms: the equations say what
// the geometry says (constant crank and rocker lengths, |theta| = 1).
TEST(NinePointSystem, VanishesOnARealFourBarInNineOfItsPositions) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    const auto planted = testing::planted_four_bar(rng);
    EXPECT_LT(relative_residual(planted.x.data(), planted.parameters.data()), 1e-13);
    EXPECT_LT(relative_residual_eliminated(planted.x.data(), planted.parameters.data()), 1e-12);
    // The rotations follow from the dyads and the displacements.
    std::vector<Complex> lifted(24);
    ASSERT_TRUE(lift_rotations(planted.x.data(), planted.parameters.data(), lifted.data()));
    for (int k = 0; k < 24; ++k) EXPECT_LT(std::abs(lifted[k] - planted.x[k]), 1e-10) << k;
    // Another four-bar does not pass through these points.
    const auto other = testing::planted_four_bar(rng);
    EXPECT_GT(relative_residual(other.x.data(), planted.parameters.data()), 1e-3);
  }
}

TEST(NinePointStartPair, SolvesBothForms) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const NinePointStartPair s = random_nine_point_start_pair(seed);
    ASSERT_EQ(s.x.size(), 24u);
    ASSERT_EQ(s.parameters.size(), 16u);
    EXPECT_LT(relative_residual(s.x.data(), s.parameters.data()), 1e-13) << seed;
    EXPECT_LT(relative_residual_eliminated(s.x.data(), s.parameters.data()), 1e-12) << seed;
    std::vector<Complex> lifted(24);
    ASSERT_TRUE(lift_rotations(s.x.data(), s.parameters.data(), lifted.data()));
    for (int k = 0; k < 24; ++k) EXPECT_LT(std::abs(lifted[k] - s.x[k]), 1e-9 * (1 + std::abs(s.x[k]))) << k;
  }
  // Different seeds, different pairs.
  EXPECT_NE(random_nine_point_start_pair(1).parameters[0], random_nine_point_start_pair(2).parameters[0]);
}

// dF/dx and dF/dp against central differences in double (step 1e-6) at random points off the solutions.
void expect_jacobians_match_differences(const homotopy::System& system, std::uint64_t seed) {
  const int n = system.num_variables(), m = system.num_parameters();
  std::mt19937_64 rng(seed);
  std::vector<Complex> x(n), p(m), f(n), jx(n * n), jp(n * m), fp(n), fm(n);
  for (int trial = 0; trial < 3; ++trial) {
    for (auto& v : x) v = testing::random_complex(rng);
    for (auto& v : p) v = testing::random_complex(rng);
    system.evaluate(x.data(), p.data(), f.data(), jx.data(), jp.data());
    const double h = 1e-6;
    for (int k = 0; k < n + m; ++k) {
      std::vector<Complex> xp = x, xm = x, pp = p, pm = p;
      if (k < n) {
        xp[k] += h, xm[k] -= h;
      } else {
        pp[k - n] += h, pm[k - n] -= h;
      }
      system.evaluate(xp.data(), pp.data(), fp.data(), nullptr, nullptr);
      system.evaluate(xm.data(), pm.data(), fm.data(), nullptr, nullptr);
      for (int i = 0; i < n; ++i) {
        const Complex fd = (fp[i] - fm[i]) / (2 * h);
        const Complex exact = k < n ? jx[i + n * k] : jp[i + n * (k - n)];
        EXPECT_LT(std::abs(fd - exact), 1e-7 * (1 + std::abs(exact))) << system.name() << " row " << i << " column " << k;
      }
    }
  }
}

TEST(NinePointSystem, JacobiansMatchCentralDifferences) { expect_jacobians_match_differences(kStandard, 21); }
TEST(NinePointEliminatedSystem, JacobiansMatchCentralDifferences) { expect_jacobians_match_differences(kEliminated, 22); }

// In double-double the same: central differences with step 1e-10 agree to about 1e-18, which only an
// evaluation carried out in double-double reaches. The double-double values also round to the double ones.
void expect_double_double_jacobians(const homotopy::System& system, std::uint64_t seed) {
  const int n = system.num_variables(), m = system.num_parameters();
  std::mt19937_64 rng(seed);
  std::vector<Complex> x(n), p(m), f(n), jx(n * n), jp(n * m);
  for (auto& v : x) v = testing::random_complex(rng);
  for (auto& v : p) v = testing::random_complex(rng);
  system.evaluate(x.data(), p.data(), f.data(), jx.data(), jp.data());
  std::vector<ComplexDD> X(x.begin(), x.end()), Pa(p.begin(), p.end()), F(n), JX(n * n), JP(n * m), FP(n), FM(n);
  system.evaluate(X.data(), Pa.data(), F.data(), JX.data(), JP.data());
  for (int i = 0; i < n; ++i) EXPECT_LT(std::abs(to_double(F[i]) - f[i]), 1e-13 * (1 + std::abs(f[i])));
  for (int i = 0; i < n * n; ++i) EXPECT_LT(std::abs(to_double(JX[i]) - jx[i]), 1e-13 * (1 + std::abs(jx[i])));
  for (int i = 0; i < n * m; ++i) EXPECT_LT(std::abs(to_double(JP[i]) - jp[i]), 1e-13 * (1 + std::abs(jp[i])));
  const DD h(1e-10);
  for (int k = 0; k < n + m; ++k) {
    std::vector<ComplexDD> xp = X, xm = X, pp = Pa, pm = Pa;
    if (k < n) {
      xp[k] += h, xm[k] -= h;
    } else {
      pp[k - n] += h, pm[k - n] -= h;
    }
    system.evaluate(xp.data(), pp.data(), FP.data(), nullptr, nullptr);
    system.evaluate(xm.data(), pm.data(), FM.data(), nullptr, nullptr);
    for (int i = 0; i < n; ++i) {
      const ComplexDD fd = (FP[i] - FM[i]) / ComplexDD(DD(2.0) * h);
      const ComplexDD exact = k < n ? JX[i + n * k] : JP[i + n * (k - n)];
      const double error = double(abs(fd - exact)), size = double(abs(exact));
      EXPECT_LT(error, 1e-16 * (1 + size)) << system.name() << " row " << i << " column " << k;
    }
  }
}

TEST(NinePointSystem, DoubleDoubleJacobiansMatchCentralDifferences) { expect_double_double_jacobians(kStandard, 31); }
TEST(NinePointEliminatedSystem, DoubleDoubleJacobiansMatchCentralDifferences) {
  expect_double_double_jacobians(kEliminated, 32);
}

}  // namespace
}  // namespace sixbar::validation
