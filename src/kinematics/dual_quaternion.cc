#include "kinematics/dual_quaternion.h"

#include <cmath>

namespace sixbar::kinematics {

DualQuaternion DualQuaternion::from_rotation_translation(const Quaternion& rotation,
                                                         const Eigen::Vector3d& translation) {
  return {rotation, 0.5 * (Quaternion::pure(translation) * rotation)};
}

Eigen::Vector3d DualQuaternion::translation() const {
  return (2.0 * (dual * real.conjugate())).vec();  // paper eq. 8
}

Eigen::Vector3d DualQuaternion::transform_point(const Eigen::Vector3d& p) const {
  return real.rotate(p) + translation();
}

DualQuaternion dh_x(double alpha, double a) {
  const double c = std::cos(alpha / 2), s = std::sin(alpha / 2);
  return {{c, s, 0, 0}, {-a / 2 * s, a / 2 * c, 0, 0}};  // paper eq. 2
}

DualQuaternion dh_z(double theta, double d) {
  const double c = std::cos(theta / 2), s = std::sin(theta / 2);
  // Paper eq. 2 as printed shows the x-axis in the dual part of Z; the screw axis of Z is z (k).
  return {{c, 0, 0, s}, {-d / 2 * s, 0, 0, d / 2 * c}};
}

}  // namespace sixbar::kinematics
