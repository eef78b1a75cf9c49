#include "trajectory/wrist_angle_fit.h"

#include <cmath>
#include <numbers>

#include "trajectory/angle_unwrap.h"
#include "trajectory/fourier_least_squares.h"

namespace sixbar::trajectory {

NearestWristAngle nearest_wrist_angle(const kinematics::TrrChain& chain, const kinematics::TrAngles& q,
                                      const Eigen::Vector3d& wingtip) {
  const Eigen::Vector3d d = wingtip - kinematics::wrist_position(chain, q);
  // The wingtip is wrist + l3 (cos psi_D e1 + sin psi_D e2), e1 = (cos psi_A, 0, -sin psi_A), e2 = y.
  const double along_e1 = d.x() * std::cos(q.psi_A) - d.z() * std::sin(q.psi_A);
  const double along_e2 = d.y();
  NearestWristAngle out;
  out.determined = std::hypot(along_e1, along_e2) > 1e-12 * (1 + d.norm());
  out.psi_D = out.determined ? std::atan2(along_e2, along_e1) : 0;
  const kinematics::TrrAngles full{q.psi_A, q.psi_B, q.psi_C, out.psi_D};
  out.distance = (kinematics::wingtip_position(chain, full) - wingtip).norm();
  return out;
}

WristAngleFit fit_wrist_angle_to_wingtip(const Motion& motion, const JointFunctionFit& fit) {
  WristAngleFit out;
  if (motion.wingtip.empty() || motion.wingtip.size() != motion.wrist.size()) {
    out.status = WristAngleFitStatus::kNoWingtip;
    return out;
  }
  if (!fit.is_success()) {
    out.status = WristAngleFitStatus::kJointFitFailed;
    return out;
  }
  const JointFunctions& f = fit.functions;
  for (std::size_t i = 0; i < motion.wingtip.size(); ++i) {
    const double phi = fit.samples.phi[fit.samples.vertex_index[i]];  // paper eq. 22 at P_k = W_i
    const NearestWristAngle best =
        nearest_wrist_angle(motion.chain, {f.psi_A.value(phi), f.psi_B.value(phi), f.psi_C.value(phi)},
                            motion.wingtip[i]);
    if (!best.determined) {
      out.status = WristAngleFitStatus::kUndetermined;
      out.bad_point = i;
      return out;
    }
    out.phi.push_back(phi);
    out.psi_D.push_back(best.psi_D);
    out.distance.push_back(best.distance);
  }
  constexpr double pi = std::numbers::pi;
  unwrap_angles(out.psi_D);
  if (out.psi_D.size() > 1 && std::abs(out.psi_D.front() - out.psi_D.back()) > pi) {
    out.status = WristAngleFitStatus::kWinds;  // the closing step V_N -> V_1 would need a jump of 2 pi
    return out;
  }
  double mean = 0;
  for (double psi : out.psi_D) mean += psi / static_cast<double>(out.psi_D.size());
  const double shift = 2 * pi * std::ceil((mean - pi) / (2 * pi));  // the mean into (-pi, pi]
  for (double& psi : out.psi_D) psi -= shift;

  const FourierLeastSquaresResult series = fit_fourier_least_squares(out.phi, out.psi_D, motion.orders.D);
  if (!series.is_success()) {
    out.status = WristAngleFitStatus::kFitFailed;
    out.fit_status = series.status;
    return out;
  }
  out.series = series.series;
  out.rms_residual = series.rms_residual;
  out.interpolates = series.interpolates;
  return out;
}

}  // namespace sixbar::trajectory
