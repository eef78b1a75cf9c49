#pragma once
// Quaternions q = w + x i + y j + z k with the Hamilton product (McCarthy & Soh, the paper's ref. [40]).
#include <cmath>

#include <Eigen/Core>

namespace sixbar::kinematics {

struct Quaternion {
  double w = 1, x = 0, y = 0, z = 0;

  static Quaternion pure(const Eigen::Vector3d& v) { return {0, v.x(), v.y(), v.z()}; }
  // The rotation by `angle` about the unit vector `axis`.
  static Quaternion rotation(const Eigen::Vector3d& axis, double angle) {
    const double s = std::sin(angle / 2);
    return {std::cos(angle / 2), s * axis.x(), s * axis.y(), s * axis.z()};
  }

  Eigen::Vector3d vec() const { return {x, y, z}; }
  double squared_norm() const { return w * w + x * x + y * y + z * z; }
  double norm() const { return std::sqrt(squared_norm()); }
  Quaternion conjugate() const { return {w, -x, -y, -z}; }

  // The rotation matrix of a unit quaternion.
  Eigen::Matrix3d rotation_matrix() const;
  // q v q* for a unit quaternion.
  Eigen::Vector3d rotate(const Eigen::Vector3d& v) const;
};

inline Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,  // Hamilton product
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Quaternion operator+(const Quaternion& a, const Quaternion& b) {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Quaternion operator-(const Quaternion& a, const Quaternion& b) {
  return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Quaternion operator*(double s, const Quaternion& q) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }

}  // namespace sixbar::kinematics
