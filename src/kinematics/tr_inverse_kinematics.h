#pragma once
// Inverse kinematics of the shoulder-elbow TR subchain (paper eq. 12, 17-20): the wrist point P gives
// psi_A, and two configurations (psi_B, psi_C), the "+" and "-" branches of eq. 19. The paper keeps "-".
//
// Quadrant-correct forms (docs/kinematics.md): eq. 12 is evaluated as psi_A = atan2(-P_z, P_x), which is
// the choice that makes eq. 16 (sec psi_A = sqrt(P_x^2 + P_z^2) / P_x) hold for every P off the y-axis;
// eq. 19's arctan(B/A) is atan2(B, A); eq. 20 is psi_C = atan2(P_y - l1 sin psi_B,
// sqrt(P_x^2 + P_z^2) - l1 cos psi_B), which satisfies eq. 13 and eq. 14 themselves, not only their ratio.
#include <Eigen/Core>

#include "kinematics/trr_chain.h"

namespace sixbar::kinematics {

enum class IkBranch { kPlus, kMinus };

enum class IkStatus {
  kSuccess,
  kOnYAxis,     // P_x = P_z = 0: eq. 12 is undefined (every psi_A reaches P)
  kOutOfReach,  // |P| outside [|l1 - l2|, l1 + l2]: eq. 19's arccos has no real value
};

struct TrIkSolutions {
  IkStatus status = IkStatus::kSuccess;
  double distance = 0;  // |P|, the distance of the wrist point from the shoulder
  TrAngles plus, minus;

  bool is_success() const { return status == IkStatus::kSuccess; }
  const TrAngles& branch(IkBranch b) const { return b == IkBranch::kPlus ? plus : minus; }
};

// Both configurations that place the wrist at P. psi_A, psi_B and psi_C are in (-pi, pi].
TrIkSolutions solve_tr_inverse_kinematics(const TrrChain& chain, const Eigen::Vector3d& P);

}  // namespace sixbar::kinematics
