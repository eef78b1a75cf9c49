#pragma once
// The TRR spatial chain of the paper (§3): a T joint at the shoulder (psi_A about the fixed y-axis, then
// psi_B), R joints at the elbow (psi_C) and the wrist (psi_D), links l1 (humerus), l2 (radius/ulna) and
// l3 (hand wing). psi_B, psi_C and psi_D are measured from the fixed y-axis (paper, after Table 1).
#include <Eigen/Core>

#include "kinematics/dual_quaternion.h"

namespace sixbar::kinematics {

struct TrrChain {
  double l1 = 0, l2 = 0, l3 = 0;

  // The wrist reaches the spherical shell |l1 - l2| <= |P| <= l1 + l2 about the shoulder.
  double min_reach() const { return l1 > l2 ? l1 - l2 : l2 - l1; }
  double max_reach() const { return l1 + l2; }
};

// Joint angles of the shoulder-elbow TR subchain.
struct TrAngles {
  double psi_A = 0, psi_B = 0, psi_C = 0;
};

// Joint angles of the whole TRR chain.
struct TrrAngles {
  double psi_A = 0, psi_B = 0, psi_C = 0, psi_D = 0;
  TrAngles tr() const { return {psi_A, psi_B, psi_C}; }
};

// D(psi_A, psi_B, psi_C, psi_D) of paper eq. 1: the frame of the wingtip.
DualQuaternion trr_displacement(const TrrChain& chain, const TrrAngles& q);
// D_TR(psi_A, psi_B, psi_C) of paper eq. 5: the frame of the wrist, aligned with the radius/ulna.
DualQuaternion tr_displacement(const TrrChain& chain, const TrAngles& q);

// Closed forms of the translations of eq. 5 and eq. 1.
Eigen::Vector3d elbow_position(const TrrChain& chain, const TrAngles& q);
Eigen::Vector3d wrist_position(const TrrChain& chain, const TrAngles& q);    // paper eq. 9-11
Eigen::Vector3d wingtip_position(const TrrChain& chain, const TrrAngles& q);

}  // namespace sixbar::kinematics
