#include "kinematics/dual_quaternion.h"

#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "random_samples.h"

namespace sixbar::kinematics {
namespace {

using testing::dual_quaternion_distance;
using testing::random_angle;
using testing::random_displacement;
using testing::random_unit_quaternion;
using testing::random_vector;

constexpr int kSamples = 200;

TEST(Quaternion, ProductIsAssociativeAndConjugateReverses) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  for (int s = 0; s < kSamples; ++s) {
    Quaternion a{g(rng), g(rng), g(rng), g(rng)}, b{g(rng), g(rng), g(rng), g(rng)}, c{g(rng), g(rng), g(rng), g(rng)};
    EXPECT_LT(testing::quaternion_distance((a * b) * c, a * (b * c)), 1e-12);
    EXPECT_LT(testing::quaternion_distance((a * b).conjugate(), b.conjugate() * a.conjugate()), 1e-12);
    EXPECT_NEAR((a * b).norm(), a.norm() * b.norm(), 1e-12);
  }
}

TEST(Quaternion, RotationMatchesAngleAxisAndMatrix) {
  std::mt19937_64 rng(12);
  for (int s = 0; s < kSamples; ++s) {
    const Eigen::Vector3d axis = random_vector(rng).normalized();
    const double angle = random_angle(rng);
    const Quaternion q = Quaternion::rotation(axis, angle);
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_LT((q.rotation_matrix() - expected).norm(), 1e-12);
    const Eigen::Vector3d p = random_vector(rng);
    EXPECT_LT((q.rotate(p) - expected * p).norm(), 1e-12);
  }
}

TEST(DualQuaternion, ProductIsAssociativeAndConjugateReverses) {
  std::mt19937_64 rng(13);
  for (int s = 0; s < kSamples; ++s) {
    const DualQuaternion a = random_displacement(rng), b = random_displacement(rng), c = random_displacement(rng);
    EXPECT_LT(dual_quaternion_distance((a * b) * c, a * (b * c)), 1e-12);
    EXPECT_LT(dual_quaternion_distance((a * b).conjugate(), b.conjugate() * a.conjugate()), 1e-12);
  }
}

TEST(DualQuaternion, ProductOfUnitsIsUnit) {
  // A unit dual quaternion has |h0| = 1 and h0 . h1 = 0 (the dual part of h h* vanishes).
  std::mt19937_64 rng(14);
  for (int s = 0; s < kSamples; ++s) {
    const DualQuaternion h = random_displacement(rng) * random_displacement(rng) * random_displacement(rng);
    const DualQuaternion hh = h * h.conjugate();
    EXPECT_NEAR(hh.real.w, 1, 1e-12);
    EXPECT_NEAR(hh.real.vec().norm(), 0, 1e-12);
    EXPECT_NEAR(hh.dual.norm(), 0, 1e-12);
  }
}

TEST(DualQuaternion, TransformOfPointMatchesRotationMatrixAndTranslation) {
  std::mt19937_64 rng(15);
  for (int s = 0; s < kSamples; ++s) {
    const Quaternion q = random_unit_quaternion(rng);
    const Eigen::Vector3d t = random_vector(rng), p = random_vector(rng);
    const DualQuaternion h = DualQuaternion::from_rotation_translation(q, t);
    EXPECT_LT((h.translation() - t).norm(), 1e-12);  // paper eq. 8
    EXPECT_LT((h.transform_point(p) - (q.rotation_matrix() * p + t)).norm(), 1e-12);
  }
}

TEST(DualQuaternion, ProductComposesDisplacements) {
  std::mt19937_64 rng(16);
  for (int s = 0; s < kSamples; ++s) {
    const DualQuaternion a = random_displacement(rng), b = random_displacement(rng);
    const Eigen::Vector3d p = random_vector(rng);
    EXPECT_LT(((a * b).transform_point(p) - a.transform_point(b.transform_point(p))).norm(), 1e-12);
  }
}

TEST(DualQuaternion, DenavitHartenbergFactorsAreScrewsAlongTheirAxes) {
  // X(alpha, a) rotates alpha about x and translates a along x; Z(theta, d) the same about and along z.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> length(-5, 5);
  for (int s = 0; s < kSamples; ++s) {
    const double angle = random_angle(rng), offset = length(rng);
    const Eigen::Vector3d p = random_vector(rng);
    const Eigen::Matrix3d Rx = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    EXPECT_LT((dh_x(angle, offset).transform_point(p) - (Rx * p + offset * Eigen::Vector3d::UnitX())).norm(), 1e-12);
    EXPECT_LT((dh_z(angle, offset).transform_point(p) - (Rz * p + offset * Eigen::Vector3d::UnitZ())).norm(), 1e-12);
  }
}

TEST(DualQuaternion, ShoulderFactorsRotateAboutTheYAxis) {
  // X(-pi/2, 0) Z(psi_A, 0) X(pi/2, 0) of paper eq. 1 turns the chain about the fixed y-axis.
  std::mt19937_64 rng(18);
  for (int s = 0; s < kSamples; ++s) {
    const double psi_A = random_angle(rng);
    const DualQuaternion h = dh_x(-std::numbers::pi / 2, 0) * dh_z(psi_A, 0) * dh_x(std::numbers::pi / 2, 0);
    const Eigen::Matrix3d Ry = Eigen::AngleAxisd(psi_A, Eigen::Vector3d::UnitY()).toRotationMatrix();
    EXPECT_LT((h.real.rotation_matrix() - Ry).norm(), 1e-12);
    EXPECT_LT(h.translation().norm(), 1e-12);
  }
}

}  // namespace
}  // namespace sixbar::kinematics
