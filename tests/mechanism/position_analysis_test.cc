#include "mechanism/position_analysis.h"

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "support/planting.h"
#include "test_support.h"

namespace sixbar::mechanism {
namespace {

// Independent method: Newton on the loop equations (paper eq. 27-28) in the four real angles
// (psi, rho, theta, mu) of S, R, T, U, from many random starts.
std::vector<double> real_psi_by_loop_newton(const Linkage& l, double phi, std::mt19937_64& rng) {
  const Complex Q = std::polar(1.0, phi);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  std::vector<double> found;
  for (int start = 0; start < 400; ++start) {
    double v[4] = {angle(rng), angle(rng), angle(rng), angle(rng)};  // psi, rho, theta, mu
    bool ok = false;
    for (int it = 0; it < 40; ++it) {
      const Complex S = std::polar(1.0, v[0]), R = std::polar(1.0, v[1]);
      const Complex T = std::polar(1.0, v[2]), U = std::polar(1.0, v[3]);
      const Complex I(0, 1);
      const Complex e1 = -1.0 + Q * l.C + R * (l.G - l.C) - S * (l.D - 1.0) - T * (l.G - l.D);
      const Complex e2 = -1.0 + Q * l.C + R * (l.H - l.C) - S * (l.F - 1.0) - U * (l.H - l.F);
      // d/d(angle) of (rotation * vector) = i * rotation * vector.
      const Complex d1[4] = {-I * S * (l.D - 1.0), I * R * (l.G - l.C), -I * T * (l.G - l.D), 0.0};
      const Complex d2[4] = {-I * S * (l.F - 1.0), I * R * (l.H - l.C), 0.0, -I * U * (l.H - l.F)};
      double J[4][5];
      for (int k = 0; k < 4; ++k) {
        J[0][k] = d1[k].real();
        J[1][k] = d1[k].imag();
        J[2][k] = d2[k].real();
        J[3][k] = d2[k].imag();
      }
      J[0][4] = -e1.real();
      J[1][4] = -e1.imag();
      J[2][4] = -e2.real();
      J[3][4] = -e2.imag();
      if (std::max(std::abs(e1), std::abs(e2)) < 1e-13) {
        ok = true;
        break;
      }
      // Gaussian elimination with partial pivoting on the 4 x 5 augmented matrix.
      bool singular = false;
      for (int c = 0; c < 4 && !singular; ++c) {
        int piv = c;
        for (int r = c + 1; r < 4; ++r)
          if (std::abs(J[r][c]) > std::abs(J[piv][c])) piv = r;
        if (std::abs(J[piv][c]) < 1e-14) singular = true;
        for (int k = 0; k < 5; ++k) std::swap(J[c][k], J[piv][k]);
        for (int r = c + 1; r < 4 && !singular; ++r) {
          const double m = J[r][c] / J[c][c];
          for (int k = c; k < 5; ++k) J[r][k] -= m * J[c][k];
        }
      }
      if (singular) break;
      double dx[4];
      for (int r = 3; r >= 0; --r) {
        double s = J[r][4];
        for (int k = r + 1; k < 4; ++k) s -= J[r][k] * dx[k];
        dx[r] = s / J[r][r];
      }
      for (int k = 0; k < 4; ++k) v[k] += std::clamp(dx[k], -0.5, 0.5);
    }
    if (!ok) continue;
    const double psi = std::remainder(v[0], 2 * 3.141592653589793);
    bool seen = false;
    for (double f : found) seen = seen || std::abs(std::remainder(f - psi, 2 * 3.141592653589793)) < 1e-8;
    if (!seen) found.push_back(psi);
  }
  std::sort(found.begin(), found.end());
  return found;
}

TEST(PositionAnalysis, SexticMatchesNewtonOnLoopEquations) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> angle(0, 6.283185307179586);
  std::vector<int> real_counts_seen(7, 0);
  for (int trial = 0; trial < 30; ++trial) {
    const Linkage l = random_linkage(rng);
    const double phi = angle(rng);
    const Positions p = solve_positions(l, phi);
    std::vector<double> sextic_psi;
    for (int k = 0; k < p.count; ++k) {
      const Configuration& c = p.configurations[k];
      if (!c.is_real) continue;
      sextic_psi.push_back(c.psi());
    }
    std::sort(sextic_psi.begin(), sextic_psi.end());
    const std::vector<double> newton_psi = real_psi_by_loop_newton(l, phi, rng);
    ASSERT_EQ(sextic_psi.size(), newton_psi.size()) << "trial " << trial;
    for (std::size_t k = 0; k < newton_psi.size(); ++k) EXPECT_NEAR(sextic_psi[k], newton_psi[k], 1e-9);
    ++real_counts_seen[sextic_psi.size()];
  }
  // docs/equations.md §4: 0, 2, 4 and 6 real configurations occur; never an odd number.
  for (int odd : {1, 3, 5}) EXPECT_EQ(real_counts_seen[std::size_t(odd)], 0);
  EXPECT_GT(real_counts_seen[0] + real_counts_seen[2] + real_counts_seen[4] + real_counts_seen[6], 0);
}

TEST(PositionAnalysis, InitialConfigurationIsARoot) {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const Linkage l = random_linkage(rng);
    const Positions p = solve_positions(l, 0.0);
    bool found = false;
    for (int k = 0; k < p.count; ++k) {
      const Configuration& c = p.configurations[k];
      if (c.is_real && std::abs(c.S - 1.0) < 1e-9) {
        found = true;
        EXPECT_NEAR(std::abs(c.R - 1.0), 0, 1e-8);
        EXPECT_NEAR(std::abs(c.T - 1.0), 0, 1e-8);
        EXPECT_NEAR(std::abs(c.U - 1.0), 0, 1e-8);
      }
    }
    EXPECT_TRUE(found);
  }
}

TEST(PositionAnalysis, ComplexConfigurationsSolveTheLoopEquations) {
  std::mt19937_64 rng(43);
  for (int trial = 0; trial < 20; ++trial) {
    const Linkage l = random_linkage(rng);
    const Positions p = solve_positions(l, 1.3);
    EXPECT_EQ(p.count, 6);
    const Sextic s = position_sextic(l, 1.3);
    const Complex Q = std::polar(1.0, 1.3);
    const Unknowns x = l.unknowns();
    for (int k = 0; k < p.count; ++k) {
      const Configuration& c = p.configurations[k];
      const double scale = std::abs(s.c[6]) * (1 + std::pow(std::abs(c.S), 6));
      EXPECT_LT(std::abs(s(c.S)), 1e-9 * scale);
      // The dyad rotations are rotations also in the complex sense: T Tb = U Ub = 1 with the barred loop
      // (paper eq. 29-30) evaluated at Sb = 1/S, Rb = 1/R (eq. 32-34).
      const auto e = equation_parts(x.data(), Q, c.S, 1.0 / Q, 1.0 / c.S);
      const Complex Tb = (e.bb + e.ab / c.R) / e.fb, Ub = (e.db + e.cb / c.R) / e.gb;
      EXPECT_NEAR(std::abs(c.T * Tb - 1.0), 0, 1e-8);
      EXPECT_NEAR(std::abs(c.U * Ub - 1.0), 0, 1e-8);
    }
  }
}

}  // namespace
}  // namespace sixbar::mechanism
