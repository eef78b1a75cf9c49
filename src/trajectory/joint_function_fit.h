#pragma once
// The first stage of the pipeline (paper §4-6): wrist polygon -> discretized points P_k (eq. 3-4) ->
// inverse kinematics on the selected branch (eq. 12, 19-21) -> crank pairing (eq. 22-23) -> Fourier fits
// (eq. 25-26), plus the fit of the hand-shaped psi_D samples (Table 3).
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "kinematics/tr_inverse_kinematics.h"
#include "trajectory/closed_polygon.h"
#include "trajectory/fourier_fit.h"
#include "trajectory/joint_functions.h"
#include "trajectory/motion.h"

namespace sixbar::trajectory {

// The discrete joint trajectory of eq. 21-23, the angles unwrapped to be continuous along the path.
struct JointSamples {
  std::vector<Eigen::Vector3d> points;    // P_k
  std::vector<std::size_t> vertex_index;  // the k with P_k = W_i
  std::vector<double> phi;                // phi_k, paper eq. 22
  std::vector<double> psi_A, psi_B, psi_C;
};

enum class StageStatus {
  kSuccess,
  kPolygonFailed,
  // A given wrist point W_i is out of reach or on the y-axis (checked before the points between them).
  kWristPointFailed,
  kInverseKinematicsFailed,
  // A joint angle turns by more than kMaxJointStep between consecutive points P_k (or between P_n and
  // P_1, closing the period): the path passes too close to the y-axis, where psi_A flips by pi, or winds
  // around it, or the spacing is too coarse for the motion. A periodic Fourier series cannot follow it.
  kDiscontinuous,
  kFitFailed,
};

inline constexpr double kMaxJointStep = 0.7853981633974483;  // pi / 4

struct JointFunctionFit {
  StageStatus status = StageStatus::kSuccess;
  // Details of a failure, for the stage that failed.
  PolygonStatus polygon_status = PolygonStatus::kSuccess;
  std::size_t bad_vertex = 0;  // kPolygonFailed with kDuplicatePoint: W_{i+1} = W_i; kWristPointFailed: W_i
  kinematics::IkStatus ik_status = kinematics::IkStatus::kSuccess;  // kWristPointFailed, kInverseKinematicsFailed
  std::size_t bad_point = 0;   // kInverseKinematicsFailed, kDiscontinuous: the 0-based k of P_k
  std::size_t bad_edge = 0;    // ... and the 0-based i of the edge W_i -> W_{i+1} it lies on
  double bad_distance = 0;     // ... and |P_k| (kWristPointFailed: |W_i|)
  FitStatus fit_status = FitStatus::kSuccess;
  Joint bad_joint = Joint::A;  // kFitFailed, kDiscontinuous
  double bad_step = 0;         // kDiscontinuous: psi(P_k) - psi(P_{k-1}), or psi(P_1) - psi(P_n) for k = 0

  JointSamples samples;
  JointFunctions functions;
  std::array<double, 4> rms_residual{};  // per joint, indexed by Joint

  bool is_success() const { return status == StageStatus::kSuccess; }
};

JointFunctionFit fit_joint_functions(const Motion& motion);

// The wrist path regenerated from the fitted psi_A..psi_C at `count` crank angles 2 pi j / count (Fig. 3).
std::vector<Eigen::Vector3d> regenerate_wrist_path(const kinematics::TrrChain& chain,
                                                   const JointFunctions& functions, std::size_t count);

// How far the rigid chain is from a wingtip point V_i whose wrist point W_i it reaches (docs/equations.md §6).
struct WingtipError {
  double phi = 0;           // the crank angle paired with W_i
  double out_of_plane = 0;  // distance of V_i from the chain's plane through the y-axis and W_i
  double best_rigid = 0;    // distance of V_i from the circle of radius l3 about W_i in that plane
  double fitted = 0;        // distance of V_i from the wingtip placed by f_A..f_D at phi
};

// One entry per wingtip point; empty when the motion has none or the fit failed.
std::vector<WingtipError> rigid_wingtip_errors(const Motion& motion, const JointFunctionFit& fit);

}  // namespace sixbar::trajectory
