#include "trajectory/joint_function_fit.h"

#include <cmath>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/motion_file.h"
#include "kinematics/trr_chain.h"

namespace sixbar::trajectory {
namespace {

// The paper's printed numbers (tests/data/magpie-paper-tables.json, transcribed from the paper).
nlohmann::json paper_tables() {
  std::ifstream in(std::string(SIXBAR_SOURCE_DIR) + "/tests/data/magpie-paper-tables.json");
  return nlohmann::json::parse(in);
}

Motion magpie() { return io::read_motion_file(std::string(SIXBAR_SOURCE_DIR) + "/data/magpie/motion.json"); }

// The largest difference between a fitted series and a printed Table 2 column.
double max_coefficient_error(const FourierSeries& f, const nlohmann::json& printed) {
  EXPECT_EQ(f.order(), printed["order"].get<int>());
  double worst = std::abs(f.constant() - printed["constant"].get<double>());
  for (int m = 0; m < f.order(); ++m) {
    worst = std::max(worst, std::abs(f.a()[static_cast<std::size_t>(m)] - printed["cos"][m].get<double>()));
    worst = std::max(worst, std::abs(f.b()[static_cast<std::size_t>(m)] - printed["sin"][m].get<double>()));
  }
  return worst;
}

TEST(JointFunctionFit, ReproducesTable2FromTheBuiltInMagpie) {
  const nlohmann::json paper = paper_tables();
  const JointFunctionFit fit = fit_joint_functions(magpie());
  ASSERT_TRUE(fit.is_success());
  // docs/equations.md §1: Table 1 rounded to 2 decimals moves psi_A..psi_C's coefficients by up to 0.015 rad;
  // Table 3 gives psi_D's to the printed 6 decimals.
  EXPECT_LT(max_coefficient_error(fit.functions.psi_A, paper["table2"]["A"]), 0.015);
  EXPECT_LT(max_coefficient_error(fit.functions.psi_B, paper["table2"]["B"]), 0.015);
  EXPECT_LT(max_coefficient_error(fit.functions.psi_C, paper["table2"]["C"]), 0.015);
  EXPECT_LT(max_coefficient_error(fit.functions.psi_D, paper["table2"]["D"]), 1e-6);
}

TEST(JointFunctionFit, Table2FollowsTheLiteralConventionOfEq22And25) {
  // With samples spaced on [0, 2 pi) and the 2/n normalization the psi_A coefficients drift further from
  // the print than with the paper's phi_n = 2 pi and 2/(n - 1): the literal reading is the paper's own.
  const nlohmann::json paper = paper_tables();
  Motion motion = magpie();
  const double literal = max_coefficient_error(fit_joint_functions(motion).functions.psi_A, paper["table2"]["A"]);
  motion.convention = FourierConvention::kPeriodic;
  const double periodic = max_coefficient_error(fit_joint_functions(motion).functions.psi_A, paper["table2"]["A"]);
  EXPECT_LT(literal, periodic);
}

TEST(JointFunctionFit, Table2PsiDFollowsFromTable3Alone) {
  const nlohmann::json paper = paper_tables();
  const auto phi = paper["table3_wrist_angle"]["phi"].get<std::vector<double>>();
  const auto psi = paper["table3_wrist_angle"]["psi_D"].get<std::vector<double>>();
  const FourierFitResult r = fit_fourier_series(phi, psi, 6, FourierConvention::kPeriodic);
  ASSERT_TRUE(r.is_success());
  EXPECT_LT(max_coefficient_error(r.series, paper["table2"]["D"]), 1e-6);
  // The literal normalization 2/(n-1) does not: the psi_D row was computed as a plain DFT.
  const FourierFitResult literal = fit_fourier_series(phi, psi, 6, FourierConvention::kLiteral);
  EXPECT_GT(max_coefficient_error(literal.series, paper["table2"]["D"]), 1e-3);
}

TEST(JointFunctionFit, SamplesAreTheMinusBranchAtTheDiscretizedPoints) {
  const Motion motion = magpie();
  const JointFunctionFit fit = fit_joint_functions(motion);
  ASSERT_TRUE(fit.is_success());
  const JointSamples& s = fit.samples;
  const std::size_t n = s.points.size();
  ASSERT_EQ(s.phi.size(), n);
  EXPECT_DOUBLE_EQ(s.phi.back(), 2 * std::numbers::pi);  // paper eq. 22
  double largest_step = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const kinematics::TrAngles q{s.psi_A[k], s.psi_B[k], s.psi_C[k]};
    EXPECT_LT((kinematics::wrist_position(motion.chain, q) - s.points[k]).norm(), 1e-12);
    const kinematics::TrIkSolutions ik = kinematics::solve_tr_inverse_kinematics(motion.chain, s.points[k]);
    EXPECT_NEAR(std::remainder(q.psi_B - ik.minus.psi_B, 2 * std::numbers::pi), 0, 1e-12);
    if (k > 0)
      for (const auto* psi : {&s.psi_A, &s.psi_B, &s.psi_C})
        largest_step = std::max(largest_step, std::abs((*psi)[k] - (*psi)[k - 1]));
  }
  EXPECT_LT(largest_step, 0.2);  // continuous along the path: no 2 pi jumps
}

TEST(JointFunctionFit, RegeneratedWristPathFollowsTheDiscretizedPath) {
  // Fig. 3: the fitted functions smooth the polygon's corners but stay near every P_k.
  const Motion motion = magpie();
  const JointFunctionFit fit = fit_joint_functions(motion);
  ASSERT_TRUE(fit.is_success());
  double worst = 0, sum = 0;
  for (std::size_t k = 0; k < fit.samples.points.size(); ++k) {
    const double phi = fit.samples.phi[k];
    const kinematics::TrAngles q{fit.functions.psi_A.value(phi), fit.functions.psi_B.value(phi),
                                 fit.functions.psi_C.value(phi)};
    const double distance = (kinematics::wrist_position(motion.chain, q) - fit.samples.points[k]).norm();
    worst = std::max(worst, distance);
    sum += distance;
  }
  const double mean = sum / static_cast<double>(fit.samples.points.size());
  // The magpie's wrist path spans about 5 in; order 4, 4, 2 fits round its corners by a few tenths.
  EXPECT_LT(mean, 0.2);
  EXPECT_LT(worst, 0.5);
  const auto path = regenerate_wrist_path(motion.chain, fit.functions, 100);
  ASSERT_EQ(path.size(), 100u);
  const kinematics::TrAngles q0{fit.functions.psi_A.value(0), fit.functions.psi_B.value(0), fit.functions.psi_C.value(0)};
  EXPECT_LT((path[0] - kinematics::wrist_position(motion.chain, q0)).norm(), 1e-12);
}

TEST(JointFunctionFit, RigidWingtipErrorIsAtLeastTheOutOfPlaneDistance) {
  // docs/equations.md §6: the rigid chain keeps the wingtip in the wrist's plane through the y-axis.
  const Motion motion = magpie();
  const JointFunctionFit fit = fit_joint_functions(motion);
  ASSERT_TRUE(fit.is_success());
  const auto errors = rigid_wingtip_errors(motion, fit);
  ASSERT_EQ(errors.size(), motion.wingtip.size());
  double worst_out_of_plane = 0;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    EXPECT_GE(errors[i].best_rigid, errors[i].out_of_plane);
    EXPECT_TRUE(std::isfinite(errors[i].fitted));
    worst_out_of_plane = std::max(worst_out_of_plane, errors[i].out_of_plane);
  }
  EXPECT_GT(worst_out_of_plane, 1.0);  // several of Table 1's wingtip points are far out of the plane
}

TEST(JointFunctionFit, UnreachableWristPointIsReportedAsGivenBeforeThePointsBetween) {
  Motion motion = magpie();
  motion.wrist[2] = {3, 0, 4};  // |W_3| = 5 > l1 + l2 = 4.1; the segment into it leaves reach before it
  JointFunctionFit fit = fit_joint_functions(motion);
  ASSERT_EQ(fit.status, StageStatus::kWristPointFailed);
  EXPECT_EQ(fit.ik_status, kinematics::IkStatus::kOutOfReach);
  EXPECT_EQ(fit.bad_vertex, 2u);
  EXPECT_DOUBLE_EQ(fit.bad_distance, 5.0);
  motion = magpie();
  motion.wrist[5] = {0, 2, 0};
  fit = fit_joint_functions(motion);
  ASSERT_EQ(fit.status, StageStatus::kWristPointFailed);
  EXPECT_EQ(fit.ik_status, kinematics::IkStatus::kOnYAxis);
  EXPECT_EQ(fit.bad_vertex, 5u);
}

TEST(JointFunctionFit, SegmentThroughTheYAxisIsReportedWithItsEdge) {
  Motion motion = magpie();
  // Both ends reachable; P_21 = (0, 1, 0) exactly, on the y-axis.
  motion.wrist = {{1, 1, 0}, {-1, 1, 0}, {2, 0, 1}};
  motion.spacing = 0.05;
  const JointFunctionFit fit = fit_joint_functions(motion);
  ASSERT_EQ(fit.status, StageStatus::kInverseKinematicsFailed);
  EXPECT_EQ(fit.ik_status, kinematics::IkStatus::kOnYAxis);
  EXPECT_EQ(fit.bad_edge, 0u);
}

TEST(JointFunctionFit, SegmentPassingCloseToTheYAxisIsADiscontinuity) {
  Motion motion = magpie();
  // The segment misses the y-axis by less than a hundredth: psi_A flips by nearly pi between samples.
  motion.wrist = {{1, 1, 1}, {-1, 1, -1}, {2, 0, 1}};
  const JointFunctionFit fit = fit_joint_functions(motion);
  ASSERT_EQ(fit.status, StageStatus::kDiscontinuous);
  EXPECT_EQ(fit.bad_joint, Joint::A);
  EXPECT_EQ(fit.bad_edge, 0u);
  EXPECT_GT(std::abs(fit.bad_step), kMaxJointStep);
}

TEST(JointFunctionFit, PathWindingAroundTheYAxisIsNotPeriodic) {
  Motion motion = magpie();
  motion.wrist = {{2, 0, 0}, {0, 0, -2}, {-2, 0, 0}, {0, 0, 2}};  // psi_A runs through a whole turn
  const JointFunctionFit fit = fit_joint_functions(motion);
  ASSERT_EQ(fit.status, StageStatus::kDiscontinuous);
  EXPECT_EQ(fit.bad_point, 0u);
  EXPECT_NEAR(std::abs(fit.bad_step), 2 * std::numbers::pi, 0.1);
}

TEST(JointFunctionFit, SegmentThroughTheUnreachableCoreIsReported) {
  Motion motion = magpie();
  // |l1 - l2| = 0.5: the segment from (1, 0, 0.1) to (-1, 0, 0.1) passes within 0.1 of the shoulder.
  motion.wrist = {{2, 1, 1}, {1, 0, 0.1}, {-1, 0, 0.1}};
  const JointFunctionFit fit = fit_joint_functions(motion);
  ASSERT_EQ(fit.status, StageStatus::kInverseKinematicsFailed);
  EXPECT_EQ(fit.ik_status, kinematics::IkStatus::kOutOfReach);
  EXPECT_EQ(fit.bad_edge, 1u);
  EXPECT_LT(fit.bad_distance, motion.chain.min_reach());
}

}  // namespace
}  // namespace sixbar::trajectory
