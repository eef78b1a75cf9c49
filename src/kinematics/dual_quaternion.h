#pragma once
// Dual quaternions h = h0 + eps h1 (eps^2 = 0) as rigid displacements, and the Denavit-Hartenberg
// factors X(alpha, a) and Z(theta, d) of paper eq. 2.
#include <Eigen/Core>

#include "kinematics/quaternion.h"

namespace sixbar::kinematics {

struct DualQuaternion {
  Quaternion real;                // h0: the rotation
  Quaternion dual{0, 0, 0, 0};    // h1 = (1/2) t h0 for a translation t

  // The displacement "rotate by `rotation`, then translate by `translation`".
  static DualQuaternion from_rotation_translation(const Quaternion& rotation,
                                                  const Eigen::Vector3d& translation);

  // Quaternion conjugate of both parts: (h0 + eps h1)* = h0* + eps h1*, so (a b)* = b* a*.
  DualQuaternion conjugate() const { return {real.conjugate(), dual.conjugate()}; }

  // The translation vector P = 2 h1 h0* (paper eq. 8).
  Eigen::Vector3d translation() const;
  // The image of point p under the displacement: h0 p h0* + P.
  Eigen::Vector3d transform_point(const Eigen::Vector3d& p) const;
};

// (a0 + eps a1)(b0 + eps b1) = a0 b0 + eps (a0 b1 + a1 b0).
inline DualQuaternion operator*(const DualQuaternion& a, const DualQuaternion& b) {
  return {a.real * b.real, a.real * b.dual + a.dual * b.real};
}

// X(alpha, a): rotation alpha about x and translation a along x (paper eq. 2).
DualQuaternion dh_x(double alpha, double a);
// Z(theta, d): rotation theta about z and translation d along z (paper eq. 2; the axis of both parts is k).
DualQuaternion dh_z(double theta, double d);

}  // namespace sixbar::kinematics
