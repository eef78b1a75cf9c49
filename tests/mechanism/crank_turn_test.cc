#include "mechanism/crank_turn.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "support/planting.h"
#include "test_support.h"

namespace sixbar::mechanism {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// How many times the branches pass crank angle phi (mod 2 pi).
int passes(const CrankTurn& turn, double phi) {
  int n = 0;
  for (const Branch& b : turn.branches) {
    const int laps = b.closed ? b.turns : 2;
    for (int lap = -1; lap <= laps; ++lap) {
      const double t = phi + kTwoPi * lap;
      if (t >= b.phi.front() && t < b.phi.back() && !(b.closed && t >= b.phi.front() + kTwoPi * b.turns)) ++n;
    }
  }
  return n;
}

// Over random linkages: at every crank angle the branches pass exactly as often as there are real roots;
// turning points are double roots of the sextic where the real count changes by two.
TEST(CrankTurn, BranchesCoverEveryRealConfiguration) {
  std::mt19937_64 rng(51);
  int with_turning_points = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const Linkage l = random_linkage(rng);
    const CrankTurn turn = trace_crank_turn(l);
    for (int k = 0; k < 50; ++k) {
      const double phi = kTwoPi * (k + 0.123) / 50;
      EXPECT_EQ(passes(turn, phi), solve_positions(l, phi).real_count()) << "trial " << trial << " phi " << phi;
    }
    with_turning_points += turn.turning_points.empty() ? 0 : 1;
    for (const TurningPoint& tp : turn.turning_points) {
      const int before = solve_positions(l, tp.phi - 1e-6).real_count();
      const int after = solve_positions(l, tp.phi + 1e-6).real_count();
      EXPECT_EQ(std::abs(before - after), 2);
      const Sextic s = position_sextic(l, tp.phi);
      const Complex S = std::polar(1.0, tp.psi);
      double scale = 0;
      for (const Complex& c : s.c) scale = std::max(scale, std::abs(c));
      EXPECT_LT(std::abs(s(S)), 1e-6 * scale);
    }
    for (const Branch& b : turn.branches) {
      ASSERT_GE(b.phi.size(), 2u);
      for (std::size_t k = 1; k < b.phi.size(); ++k) EXPECT_GE(b.phi[k], b.phi[k - 1]);
      // psi is continuous along a branch: no jump larger than the turn over the largest step.
      for (std::size_t k = 1; k < b.phi.size(); ++k) EXPECT_LT(std::abs(b.psi[k] - b.psi[k - 1]), 0.5);
      EXPECT_EQ(b.closed, b.start_turning_point < 0 && b.end_turning_point < 0);
      EXPECT_GE(b.circuit, 0);
    }
  }
  EXPECT_GT(with_turning_points, 0);  // the sample exercises turning points
}

// Each turning point joins exactly two open branches, and each such branch starts or ends on it. The
// sample must contain turning points, or the test would pass on nothing.
TEST(CrankTurn, OpenBranchesPairUpAtTurningPoints) {
  std::mt19937_64 rng(52);
  std::size_t turning_points = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const CrankTurn turn = trace_crank_turn(random_linkage(rng));
    turning_points += turn.turning_points.size();
    std::vector<int> uses(turn.turning_points.size(), 0);
    // The branch's end sample is the turning point itself (phi mod 2 pi, psi mod 2 pi).
    auto expect_at = [&](const Branch& b, int index, std::size_t k) {
      const TurningPoint& tp = turn.turning_points[std::size_t(index)];
      EXPECT_NEAR(std::remainder(b.phi[k] - tp.phi, kTwoPi), 0, 1e-6) << "trial " << trial;
      EXPECT_NEAR(std::remainder(b.psi[k] - tp.psi, kTwoPi), 0, 1e-3) << "trial " << trial;
    };
    for (const Branch& b : turn.branches) {
      if (b.start_turning_point >= 0) {
        ++uses[std::size_t(b.start_turning_point)];
        expect_at(b, b.start_turning_point, 0);
      }
      if (b.end_turning_point >= 0) {
        ++uses[std::size_t(b.end_turning_point)];
        expect_at(b, b.end_turning_point, b.phi.size() - 1);
      }
    }
    for (int u : uses) EXPECT_EQ(u, 2) << "trial " << trial;  // two real configurations meet at each
  }
  EXPECT_GE(turning_points, 10u);  // the sample exercises turning points
}

TEST(CrankTurn, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * kTwoPi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.5 * kTwoPi), 0.5 * kTwoPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.25), -0.25, 0);
}

}  // namespace
}  // namespace sixbar::mechanism
