#include "trajectory/wrist_angle_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "io/motion_file.h"
#include "kinematics/trr_chain.h"

namespace sixbar::trajectory {
namespace {

Motion magpie() { return io::read_motion_file(std::string(SIXBAR_SOURCE_DIR) + "/data/magpie/motion.json"); }

double angle_difference(double a, double b) { return std::remainder(a - b, 2 * std::numbers::pi); }

TEST(NearestWristAngle, RecoversTheAngleOfAWingtipTheChainReaches) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), length(0.5, 8);
  for (int trial = 0; trial < 200; ++trial) {
    const kinematics::TrrChain chain{length(rng), length(rng), length(rng)};
    const kinematics::TrrAngles q{angle(rng), angle(rng), angle(rng), angle(rng)};
    const NearestWristAngle best = nearest_wrist_angle(chain, q.tr(), kinematics::wingtip_position(chain, q));
    ASSERT_TRUE(best.determined);
    EXPECT_NEAR(angle_difference(best.psi_D, q.psi_D), 0, 1e-12) << trial;
    EXPECT_LT(best.distance, 1e-12 * (1 + chain.l1 + chain.l2 + chain.l3)) << trial;
  }
}

TEST(NearestWristAngle, NoOtherAngleComesNearer) {
  // A second method: scan psi_D finely and refine the best sample by golden section.
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), coordinate(-8, 8);
  const kinematics::TrrChain chain{1.8, 2.3, 7.6};
  for (int trial = 0; trial < 50; ++trial) {
    const kinematics::TrAngles q{angle(rng), angle(rng), angle(rng)};
    const Eigen::Vector3d V(coordinate(rng), coordinate(rng), coordinate(rng));
    auto distance = [&](double psi_D) {
      return (kinematics::wingtip_position(chain, {q.psi_A, q.psi_B, q.psi_C, psi_D}) - V).norm();
    };
    const NearestWristAngle best = nearest_wrist_angle(chain, q, V);
    EXPECT_NEAR(best.distance, distance(best.psi_D), 1e-12);
    double scan_best = 1e300, scan_angle = 0;
    for (int k = 0; k < 3600; ++k) {
      const double psi = -M_PI + 2 * M_PI * k / 3600;
      if (distance(psi) < scan_best) scan_best = distance(psi), scan_angle = psi;
    }
    double lo = scan_angle - 2 * M_PI / 3600, hi = scan_angle + 2 * M_PI / 3600;
    for (int it = 0; it < 80; ++it) {
      const double m1 = lo + (hi - lo) * 0.382, m2 = lo + (hi - lo) * 0.618;
      if (distance(m1) < distance(m2)) hi = m2;
      else lo = m1;
    }
    EXPECT_LE(best.distance, distance(0.5 * (lo + hi)) + 1e-12) << trial;
    EXPECT_NEAR(angle_difference(best.psi_D, 0.5 * (lo + hi)), 0, 1e-6) << trial;
  }
}

TEST(NearestWristAngle, AWingtipOnTheWristAxisIsUndetermined) {
  const kinematics::TrrChain chain{1.8, 2.3, 7.6};
  const kinematics::TrAngles q{0.4, -0.3, 0.6};
  const Eigen::Vector3d normal(std::sin(q.psi_A), 0, std::cos(q.psi_A));  // the chain plane's normal
  EXPECT_FALSE(nearest_wrist_angle(chain, q, kinematics::wrist_position(chain, q) + 3 * normal).determined);
}

// The magpie's wrist path with wingtip points placed by the fitted psi_A..psi_C and a known psi_D = g(phi)
// at each W_i's crank angle: the wingtip of a rigid chain, which auto must give back.
struct PlantedWingtip {
  Motion motion;
  JointFunctionFit fit;
};

PlantedWingtip plant_wingtip(const FourierSeries& g, int order) {
  PlantedWingtip p{magpie(), {}};
  p.motion.orders.D = order;
  p.fit = fit_joint_functions(p.motion);
  EXPECT_TRUE(p.fit.is_success());
  const JointFunctions& f = p.fit.functions;
  for (std::size_t i = 0; i < p.motion.wrist.size(); ++i) {
    const double phi = p.fit.samples.phi[p.fit.samples.vertex_index[i]];
    p.motion.wingtip[i] = kinematics::wingtip_position(
        p.motion.chain, {f.psi_A.value(phi), f.psi_B.value(phi), f.psi_C.value(phi), g.value(phi)});
  }
  return p;
}

TEST(WristAngleFit, RecoversAPlantedWristAngleAtTheWingtipPoints) {
  const FourierSeries g(-0.3, {-0.15, 0.2, -0.07}, {0.58, -0.05, -0.11});
  const PlantedWingtip p = plant_wingtip(g, 3);  // 7 coefficients, 8 points: least squares
  const WristAngleFit wrist = fit_wrist_angle_to_wingtip(p.motion, p.fit);
  ASSERT_TRUE(wrist.is_success());
  ASSERT_EQ(wrist.psi_D.size(), p.motion.wrist.size());
  EXPECT_FALSE(wrist.interpolates);
  for (std::size_t i = 0; i < wrist.psi_D.size(); ++i) {
    EXPECT_NEAR(wrist.psi_D[i], g.value(wrist.phi[i]), 1e-12) << i;
    EXPECT_LT(wrist.distance[i], 1e-12) << i;
  }
  EXPECT_NEAR(wrist.series.constant(), g.constant(), 1e-10);
  for (std::size_t m = 0; m < 3; ++m) {
    EXPECT_NEAR(wrist.series.a()[m], g.a()[m], 1e-10) << m + 1;
    EXPECT_NEAR(wrist.series.b()[m], g.b()[m], 1e-10) << m + 1;
  }
}

TEST(WristAngleFit, APlantedAngleFarFromZeroComesBackUnwrappedNearItsMean) {
  const FourierSeries g(2.9, {0.3}, {0.4});  // crosses +-pi: atan2 wraps it, unwrap must undo that
  const PlantedWingtip p = plant_wingtip(g, 6);  // 13 coefficients, 8 points: the smoothest interpolant
  const WristAngleFit wrist = fit_wrist_angle_to_wingtip(p.motion, p.fit);
  ASSERT_TRUE(wrist.is_success());
  EXPECT_TRUE(wrist.interpolates);
  for (std::size_t i = 0; i < wrist.psi_D.size(); ++i) {
    EXPECT_NEAR(wrist.psi_D[i], g.value(wrist.phi[i]), 1e-12) << i;
    EXPECT_NEAR(wrist.series.value(wrist.phi[i]), g.value(wrist.phi[i]), 1e-10) << i;
  }
}

// A motion made by a rigid chain: W_i and V_i from chosen psi_A..psi_D at t_i = 2 pi i / 12.
struct ChainMotion {
  Motion motion;
  FourierSeries g_A{-0.4, {-0.8, 0.1}, {0.2, 0.1}}, g_B{-0.8, {0.36, 0.19}, {0.22, -0.07}};
  FourierSeries g_C{0.74, {0.0}, {-0.41}}, g_D{-0.3, {-0.15, 0.2}, {0.58, -0.05}};
  std::vector<kinematics::TrrAngles> q;  // the angles that made W_i and V_i
};

ChainMotion chain_motion() {
  ChainMotion c;
  c.motion.chain = {1.8, 2.3, 7.6};
  c.motion.orders = {2, 2, 1, 2};
  for (int i = 0; i < 12; ++i) {
    const double t = 2 * std::numbers::pi * i / 12;
    c.q.push_back({c.g_A.value(t), c.g_B.value(t), c.g_C.value(t), c.g_D.value(t)});
    c.motion.wrist.push_back(kinematics::wrist_position(c.motion.chain, c.q.back().tr()));
    c.motion.wingtip.push_back(kinematics::wingtip_position(c.motion.chain, c.q.back()));
    if (i % 2 == 0) {  // a stand-in for Table 3, which the default psi_D fit needs
      c.motion.wrist_angle.phi.push_back(t);
      c.motion.wrist_angle.psi_D.push_back(c.g_D.value(t));
    }
  }
  return c;
}

TEST(WristAngleFit, OnARigidChainMotionAutoComesAsNearAsTheAngleThatMadeTheWingtip) {
  const ChainMotion c = chain_motion();
  const Motion& m = c.motion;
  const JointFunctionFit fit = fit_joint_functions(m);
  ASSERT_TRUE(fit.is_success());
  const WristAngleFit wrist = fit_wrist_angle_to_wingtip(m, fit);
  ASSERT_TRUE(wrist.is_success());
  EXPECT_FALSE(wrist.interpolates);  // 12 points, 5 coefficients: least squares
  const JointFunctions& f = fit.functions;
  for (std::size_t i = 0; i < m.wrist.size(); ++i) {
    const double phi = wrist.phi[i];
    const kinematics::TrAngles fitted{f.psi_A.value(phi), f.psi_B.value(phi), f.psi_C.value(phi)};
    // No wrist angle does better at the fitted wrist, the one that made V_i included.
    const kinematics::TrrAngles made{fitted.psi_A, fitted.psi_B, fitted.psi_C, c.q[i].psi_D};
    EXPECT_LE(wrist.distance[i], (kinematics::wingtip_position(m.chain, made) - m.wingtip[i]).norm() + 1e-12) << i;
    // The fitted wrist Q is delta from W_i and its plane turned by Delta: the in-plane direction of V_i - Q
    // turns by at most asin(delta / (l3 cos Delta)) from moving the centre, plus Delta^2 from the tilt.
    const double delta = (kinematics::wrist_position(m.chain, fitted) - m.wrist[i]).norm();
    const double tilt = std::abs(angle_difference(fitted.psi_A, c.q[i].psi_A));
    const double bound = std::asin(std::min(1.0, delta / (m.chain.l3 * std::cos(tilt)))) + tilt * tilt;
    EXPECT_LE(std::abs(angle_difference(wrist.psi_D[i], c.q[i].psi_D)), bound + 1e-12) << i;
  }
}

TEST(WristAngleFit, AWristAngleThatTurnsAWholeRevolutionIsRefused) {
  const FourierSeries g(0, {}, {});
  PlantedWingtip p = plant_wingtip(g, 6);
  const JointFunctions& f = p.fit.functions;
  for (std::size_t i = 0; i < p.motion.wrist.size(); ++i) {  // psi_D = phi: one turn a period
    const double phi = p.fit.samples.phi[p.fit.samples.vertex_index[i]];
    p.motion.wingtip[i] = kinematics::wingtip_position(
        p.motion.chain, {f.psi_A.value(phi), f.psi_B.value(phi), f.psi_C.value(phi), phi});
  }
  EXPECT_EQ(fit_wrist_angle_to_wingtip(p.motion, p.fit).status, WristAngleFitStatus::kWinds);
}

TEST(WristAngleFit, NeedsOneWingtipPointPerWristPoint) {
  Motion m = magpie();
  const JointFunctionFit fit = fit_joint_functions(m);
  m.wingtip.pop_back();
  EXPECT_EQ(fit_wrist_angle_to_wingtip(m, fit).status, WristAngleFitStatus::kNoWingtip);
  m.wingtip.clear();
  EXPECT_EQ(fit_wrist_angle_to_wingtip(m, fit).status, WristAngleFitStatus::kNoWingtip);
}

TEST(WristAngleFit, OnTheMagpieAutoIsNeverFartherFromTheWingtipThanTable3) {
  const Motion m = magpie();
  JointFunctionFit fit = fit_joint_functions(m);
  ASSERT_TRUE(fit.is_success());
  const std::vector<WingtipError> table = rigid_wingtip_errors(m, fit);
  const WristAngleFit wrist = fit_wrist_angle_to_wingtip(m, fit);
  ASSERT_TRUE(wrist.is_success());
  // 8 points, order 6: the series passes through each least-squares angle, so the pointwise optimum
  // survives the fit; with at least 13 points it would be a least-squares compromise and could lose.
  ASSERT_TRUE(wrist.interpolates);
  fit.functions.psi_D = wrist.series;
  const std::vector<WingtipError> automatic = rigid_wingtip_errors(m, fit);
  ASSERT_EQ(automatic.size(), table.size());
  double gained = 0;
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_NEAR(automatic[i].fitted, wrist.distance[i], 1e-9) << i;
    EXPECT_LE(automatic[i].fitted, table[i].fitted + 1e-12) << i;
    gained = std::max(gained, table[i].fitted - automatic[i].fitted);
  }
  EXPECT_GT(gained, 1.0);  // V_7: Table 3's psi_D misses by 7.2 in, the nearest by 3.6
}

}  // namespace
}  // namespace sixbar::trajectory
