#pragma once
// Seeded random samples shared by the kinematics tests.
#include <cmath>
#include <numbers>
#include <random>

#include "kinematics/dual_quaternion.h"

namespace sixbar::kinematics::testing {

inline Quaternion random_unit_quaternion(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Quaternion q{g(rng), g(rng), g(rng), g(rng)};
  return (1 / q.norm()) * q;
}

inline Eigen::Vector3d random_vector(std::mt19937_64& rng, double scale = 3) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

inline DualQuaternion random_displacement(std::mt19937_64& rng) {
  return DualQuaternion::from_rotation_translation(random_unit_quaternion(rng), random_vector(rng));
}

inline double random_angle(std::mt19937_64& rng) {
  return std::uniform_real_distribution<double>(-std::numbers::pi, std::numbers::pi)(rng);
}

inline double quaternion_distance(const Quaternion& a, const Quaternion& b) { return (a - b).norm(); }

inline double dual_quaternion_distance(const DualQuaternion& a, const DualQuaternion& b) {
  return quaternion_distance(a.real, b.real) + quaternion_distance(a.dual, b.dual);
}

// The distance between two angles on the circle.
inline double angle_distance(double a, double b) { return std::abs(std::remainder(a - b, 2 * std::numbers::pi)); }

}  // namespace sixbar::kinematics::testing
