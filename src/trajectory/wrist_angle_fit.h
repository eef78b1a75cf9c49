#pragma once
// psi_D chosen from the wingtip points instead of Table 3 (`sixbar fit --wrist-angle auto`, docs/kinematics.md):
// at the crank angle phi_i paired with each W_i, with psi_A..psi_C from the fitted functions, the wrist angle
// that brings the rigid chain's wingtip nearest to V_i, unwrapped over the period and fitted by a Fourier
// series of the motion's psi_D order (fourier_least_squares.h).
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "kinematics/trr_chain.h"
#include "trajectory/fourier_fit.h"
#include "trajectory/fourier_series.h"
#include "trajectory/joint_function_fit.h"
#include "trajectory/motion.h"

namespace sixbar::trajectory {

struct NearestWristAngle {
  double psi_D = 0;
  double distance = 0;     // |wingtip(q, psi_D) - V|, the least over every psi_D
  bool determined = true;  // false when V lies on the circle's axis: every psi_D is as near
};

// As psi_D turns, the wingtip runs on the circle of radius l3 about the wrist in the chain's plane (paper
// eq. 9-11), so the nearest point is the in-plane direction of V - wrist: one minimum, in closed form.
NearestWristAngle nearest_wrist_angle(const kinematics::TrrChain& chain, const kinematics::TrAngles& q,
                                      const Eigen::Vector3d& wingtip);

enum class WristAngleFitStatus {
  kSuccess,
  kNoWingtip,        // the motion has no wingtip points (or not one per wrist point)
  kJointFitFailed,   // the fit of psi_A..psi_C it starts from failed
  kUndetermined,     // V_i lies on the axis of the wingtip's circle (bad_point)
  kWinds,            // psi_D turns through a whole revolution over the period: no Fourier series follows it
  kFitFailed,        // the Fourier fit failed (fit_status)
};

struct WristAngleFit {
  WristAngleFitStatus status = WristAngleFitStatus::kSuccess;
  std::size_t bad_point = 0;  // kUndetermined: the 0-based i of V_i
  FitStatus fit_status = FitStatus::kSuccess;

  std::vector<double> phi;       // phi_i, the crank angle paired with W_i
  std::vector<double> psi_D;     // the nearest wrist angle at phi_i, unwrapped, its mean in (-pi, pi]
  std::vector<double> distance;  // the least wingtip distance at phi_i (before the Fourier fit)
  FourierSeries series;          // f_D of the motion's order
  double rms_residual = 0;       // of the series at the samples
  bool interpolates = false;     // fewer samples than coefficients: the series passes through each

  bool is_success() const { return status == WristAngleFitStatus::kSuccess; }
};

WristAngleFit fit_wrist_angle_to_wingtip(const Motion& motion, const JointFunctionFit& fit);

}  // namespace sixbar::trajectory
