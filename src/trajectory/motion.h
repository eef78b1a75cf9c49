#pragma once
// A target motion of a TRR chain (paper §3-6): the chain, the wrist points W_i of one period at equal
// time steps, optional wingtip points V_i, and the hand-shaped wrist-angle samples psi_D(phi) (Table 3).
// docs/motion-file.md describes the file that holds one.
#include <vector>

#include <Eigen/Core>

#include "kinematics/tr_inverse_kinematics.h"
#include "kinematics/trr_chain.h"
#include "trajectory/crank_pairing.h"

namespace sixbar::trajectory {

struct JointOrders {
  int A = 4, B = 4, C = 2, D = 6;  // the orders of Table 2
};

struct WristAngleSamples {
  std::vector<double> phi, psi_D;  // equally spaced on [0, 2 pi), FourierConvention::kPeriodic
};

struct Motion {
  kinematics::TrrChain chain;
  std::vector<Eigen::Vector3d> wrist;    // W_1 .. W_N
  std::vector<Eigen::Vector3d> wingtip;  // V_1 .. V_N, or empty
  double spacing = 0.05;                 // Delta P of paper eq. 3
  kinematics::IkBranch branch = kinematics::IkBranch::kMinus;
  JointOrders orders;
  WristAngleSamples wrist_angle;
  FourierConvention convention = FourierConvention::kLiteral;  // of the psi_A..psi_C fits
};

}  // namespace sixbar::trajectory
