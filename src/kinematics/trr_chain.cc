#include "kinematics/trr_chain.h"

#include <cmath>
#include <numbers>

namespace sixbar::kinematics {
namespace {

// The shoulder frame X(-pi/2, 0) Z(psi_A, 0) X(pi/2, 0): a rotation by psi_A about the fixed y-axis.
DualQuaternion shoulder_frame(double psi_A) {
  constexpr double half_pi = std::numbers::pi / 2;
  return dh_x(-half_pi, 0) * dh_z(psi_A, 0) * dh_x(half_pi, 0);  // paper eq. 1, first three factors
}

// A point (u, v) of the chain's plane, turned by psi_A about the y-axis.
Eigen::Vector3d from_chain_plane(double psi_A, double u, double v) {
  return {std::cos(psi_A) * u, v, -std::sin(psi_A) * u};  // paper eq. 9-11
}

}  // namespace

DualQuaternion tr_displacement(const TrrChain& chain, const TrAngles& q) {
  return shoulder_frame(q.psi_A) * dh_z(q.psi_B, 0) * dh_x(0, chain.l1) * dh_z(q.psi_C - q.psi_B, 0) *
         dh_x(0, chain.l2);  // paper eq. 5
}

DualQuaternion trr_displacement(const TrrChain& chain, const TrrAngles& q) {
  return tr_displacement(chain, q.tr()) * dh_z(q.psi_D - q.psi_C, 0) * dh_x(0, chain.l3);  // paper eq. 1
}

Eigen::Vector3d elbow_position(const TrrChain& chain, const TrAngles& q) {
  return from_chain_plane(q.psi_A, chain.l1 * std::cos(q.psi_B), chain.l1 * std::sin(q.psi_B));
}

Eigen::Vector3d wrist_position(const TrrChain& chain, const TrAngles& q) {
  const double u = chain.l1 * std::cos(q.psi_B) + chain.l2 * std::cos(q.psi_C);
  const double v = chain.l1 * std::sin(q.psi_B) + chain.l2 * std::sin(q.psi_C);
  return from_chain_plane(q.psi_A, u, v);  // paper eq. 9-11
}

Eigen::Vector3d wingtip_position(const TrrChain& chain, const TrrAngles& q) {
  const double u = chain.l1 * std::cos(q.psi_B) + chain.l2 * std::cos(q.psi_C) + chain.l3 * std::cos(q.psi_D);
  const double v = chain.l1 * std::sin(q.psi_B) + chain.l2 * std::sin(q.psi_C) + chain.l3 * std::sin(q.psi_D);
  return from_chain_plane(q.psi_A, u, v);  // translation of eq. 1, expanded as eq. 9-11
}

}  // namespace sixbar::kinematics
