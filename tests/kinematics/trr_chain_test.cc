#include "kinematics/trr_chain.h"

#include <cmath>

#include <gtest/gtest.h>

#include "random_samples.h"

namespace sixbar::kinematics {
namespace {

using testing::random_angle;

TrrChain random_chain(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> length(0.2, 8);
  return {length(rng), length(rng), length(rng)};
}

TEST(TrrChain, ClosedFormWristMatchesDualQuaternionProduct) {
  // Paper eq. 9-11 against the translation (eq. 8) of the product of eq. 5.
  std::mt19937_64 rng(21);
  for (int s = 0; s < 300; ++s) {
    const TrrChain chain = random_chain(rng);
    const TrAngles q{random_angle(rng), random_angle(rng), random_angle(rng)};
    const DualQuaternion D = tr_displacement(chain, q);
    EXPECT_LT((D.translation() - wrist_position(chain, q)).norm(), 1e-12);
    // eq. 7: the primal part is cos(psi_A/2) cos(psi_C/2) + {sin sin, sin cos, cos sin} (up to sign).
    const double ca = std::cos(q.psi_A / 2), sa = std::sin(q.psi_A / 2);
    const double cc = std::cos(q.psi_C / 2), sc = std::sin(q.psi_C / 2);
    const Quaternion h0{ca * cc, sa * sc, sa * cc, ca * sc};
    EXPECT_LT(std::min((D.real - h0).norm(), (D.real + h0).norm()), 1e-12);
  }
}

TEST(TrrChain, ClosedFormWingtipMatchesDualQuaternionProduct) {
  std::mt19937_64 rng(22);
  for (int s = 0; s < 300; ++s) {
    const TrrChain chain = random_chain(rng);
    const TrrAngles q{random_angle(rng), random_angle(rng), random_angle(rng), random_angle(rng)};
    EXPECT_LT((trr_displacement(chain, q).translation() - wingtip_position(chain, q)).norm(), 1e-12);
  }
}

TEST(TrrChain, LinksHaveTheirLengthsAndStayInOnePlaneThroughTheYAxis) {
  std::mt19937_64 rng(23);
  for (int s = 0; s < 300; ++s) {
    const TrrChain chain = random_chain(rng);
    const TrrAngles q{random_angle(rng), random_angle(rng), random_angle(rng), random_angle(rng)};
    const Eigen::Vector3d E = elbow_position(chain, q.tr()), W = wrist_position(chain, q.tr());
    const Eigen::Vector3d V = wingtip_position(chain, q);
    EXPECT_NEAR(E.norm(), chain.l1, 1e-12);
    EXPECT_NEAR((W - E).norm(), chain.l2, 1e-12);
    EXPECT_NEAR((V - W).norm(), chain.l3, 1e-12);
    // docs/equations.md §6: shoulder, elbow, wrist and wingtip lie in the plane with normal (sin psi_A, 0, cos psi_A).
    const Eigen::Vector3d normal(std::sin(q.psi_A), 0, std::cos(q.psi_A));
    EXPECT_NEAR(E.dot(normal), 0, 1e-12);
    EXPECT_NEAR(W.dot(normal), 0, 1e-12);
    EXPECT_NEAR(V.dot(normal), 0, 1e-12);
    // psi_B is the angle of the humerus from the y-axis side: its y-component is l1 sin psi_B.
    EXPECT_NEAR(E.y(), chain.l1 * std::sin(q.psi_B), 1e-12);
  }
}

}  // namespace
}  // namespace sixbar::kinematics
