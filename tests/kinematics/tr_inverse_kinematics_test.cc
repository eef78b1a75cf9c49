#include "kinematics/tr_inverse_kinematics.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "random_samples.h"

namespace sixbar::kinematics {
namespace {

using testing::angle_distance;
using testing::random_angle;

// A random point of the reachable shell |l1 - l2| < |P| < l1 + l2, in any octant.
Eigen::Vector3d random_reachable_point(const TrrChain& chain, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> radius(chain.min_reach() + 1e-3, chain.max_reach() - 1e-3);
  return testing::random_vector(rng).normalized() * radius(rng);
}

TEST(TrInverseKinematics, ForwardOfInverseIsIdentityOnBothBranches) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> length(0.3, 5);
  int octants_seen[8] = {};
  for (int s = 0; s < 2000; ++s) {
    const TrrChain chain{length(rng), length(rng), 1};
    const Eigen::Vector3d P = random_reachable_point(chain, rng);
    ++octants_seen[(P.x() > 0) + 2 * (P.y() > 0) + 4 * (P.z() > 0)];
    const TrIkSolutions ik = solve_tr_inverse_kinematics(chain, P);
    ASSERT_TRUE(ik.is_success());
    EXPECT_NEAR(ik.distance, P.norm(), 1e-12);
    for (IkBranch branch : {IkBranch::kPlus, IkBranch::kMinus}) {
      const TrAngles& q = ik.branch(branch);
      EXPECT_LT((wrist_position(chain, q) - P).norm(), 1e-9 * chain.max_reach()) << "P = " << P.transpose();
      for (double angle : {q.psi_A, q.psi_B, q.psi_C}) {
        EXPECT_GT(angle, -std::numbers::pi - 1e-15);
        EXPECT_LE(angle, std::numbers::pi + 1e-15);
      }
    }
  }
  for (int count : octants_seen) EXPECT_GT(count, 0);
}

TEST(TrInverseKinematics, InverseOfForwardRecoversTheConfigurationOnOneBranch) {
  // For angles that put the wrist on the x side of its plane (l1 cos psi_B + l2 cos psi_C > 0, the case
  // psi_A = atan2(-P_z, P_x) describes), one branch gives back the angles themselves.
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> length(0.3, 5);
  int matched_plus = 0, matched_minus = 0;
  for (int s = 0; s < 2000; ++s) {
    const TrrChain chain{length(rng), length(rng), 1};
    const TrAngles q{random_angle(rng), random_angle(rng), random_angle(rng)};
    const double u = chain.l1 * std::cos(q.psi_B) + chain.l2 * std::cos(q.psi_C);
    if (u < 1e-3) continue;
    const TrIkSolutions ik = solve_tr_inverse_kinematics(chain, wrist_position(chain, q));
    ASSERT_TRUE(ik.is_success());
    auto matches = [&](const TrAngles& r) {
      return angle_distance(r.psi_A, q.psi_A) < 1e-8 && angle_distance(r.psi_B, q.psi_B) < 1e-6 &&
             angle_distance(r.psi_C, q.psi_C) < 1e-6;
    };
    const bool plus = matches(ik.plus), minus = matches(ik.minus);
    EXPECT_TRUE(plus || minus);
    matched_plus += plus;
    matched_minus += minus;
  }
  EXPECT_GT(matched_plus, 100);
  EXPECT_GT(matched_minus, 100);
}

TEST(TrInverseKinematics, MinusBranchPutsTheElbowOnTheOtherSideOfTheShoulderWristLine) {
  // Eq. 19: psi_B^- < atan2(B, A) < psi_B^+, so the elbows of the two branches mirror across the line
  // from the shoulder to the wrist in the chain's plane.
  std::mt19937_64 rng(33);
  const TrrChain chain{1.8, 2.3, 7.6};
  for (int s = 0; s < 500; ++s) {
    const Eigen::Vector3d P = random_reachable_point(chain, rng);
    const TrIkSolutions ik = solve_tr_inverse_kinematics(chain, P);
    ASSERT_TRUE(ik.is_success());
    const Eigen::Vector3d Ep = elbow_position(chain, ik.plus), Em = elbow_position(chain, ik.minus);
    const Eigen::Vector3d normal(std::sin(ik.plus.psi_A), 0, std::cos(ik.plus.psi_A));
    const double side_plus = P.cross(Ep).dot(normal), side_minus = P.cross(Em).dot(normal);
    EXPECT_LT(side_plus * side_minus, 1e-12);
  }
}

TEST(TrInverseKinematics, PointOnTheYAxisIsReported) {
  const TrrChain chain{1.8, 2.3, 7.6};
  EXPECT_EQ(solve_tr_inverse_kinematics(chain, {0, 2, 0}).status, IkStatus::kOnYAxis);
  EXPECT_EQ(solve_tr_inverse_kinematics(chain, {0, -3, 0}).status, IkStatus::kOnYAxis);
  EXPECT_TRUE(solve_tr_inverse_kinematics(chain, {1e-6, 2, 0}).is_success());
}

TEST(TrInverseKinematics, PointOutOfReachIsReportedWithItsDistance) {
  const TrrChain chain{1.8, 2.3, 7.6};
  const TrIkSolutions far = solve_tr_inverse_kinematics(chain, {3, 0, 4});
  EXPECT_EQ(far.status, IkStatus::kOutOfReach);
  EXPECT_DOUBLE_EQ(far.distance, 5);
  EXPECT_EQ(solve_tr_inverse_kinematics(chain, {0.3, 0, 0}).status, IkStatus::kOutOfReach);  // inside |l1 - l2|
  // On the outer boundary both branches coincide: the arm is straight.
  const TrIkSolutions straight = solve_tr_inverse_kinematics(chain, {4.1, 0, 0});
  ASSERT_TRUE(straight.is_success());
  EXPECT_NEAR(straight.plus.psi_B, straight.minus.psi_B, 1e-6);
  EXPECT_NEAR(straight.minus.psi_B, 0, 1e-6);
}

}  // namespace
}  // namespace sixbar::kinematics
