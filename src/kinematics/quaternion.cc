#include "kinematics/quaternion.h"

namespace sixbar::kinematics {

Eigen::Matrix3d Quaternion::rotation_matrix() const {
  Eigen::Matrix3d r;
  r << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  // standard unit-quaternion form
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return r;
}

Eigen::Vector3d Quaternion::rotate(const Eigen::Vector3d& v) const {
  return ((*this) * Quaternion::pure(v) * conjugate()).vec();
}

}  // namespace sixbar::kinematics
