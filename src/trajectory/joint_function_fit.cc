#include "trajectory/joint_function_fit.h"

#include <cmath>
#include <numbers>

#include "kinematics/trr_chain.h"
#include "trajectory/angle_unwrap.h"

namespace sixbar::trajectory {
namespace {

// The 0-based i of the edge W_i -> W_{i+1} that holds P_k.
std::size_t edge_of(const std::vector<std::size_t>& vertex_index, std::size_t k) {
  std::size_t i = 0;
  while (i + 1 < vertex_index.size() && vertex_index[i + 1] <= k) ++i;
  return i;
}

}  // namespace

JointFunctionFit fit_joint_functions(const Motion& motion) {
  JointFunctionFit out;
  PolygonDiscretization polygon = discretize_closed_polygon(motion.wrist, motion.spacing);  // paper eq. 3-4
  if (!polygon.is_success()) {
    out.status = StageStatus::kPolygonFailed;
    out.polygon_status = polygon.status;
    out.bad_vertex = polygon.bad_vertex;
    return out;
  }
  // The given points first, so that an unreachable one is named as the user wrote it (paper eq. 12, 19).
  for (std::size_t i = 0; i < motion.wrist.size(); ++i) {
    const kinematics::TrIkSolutions ik = kinematics::solve_tr_inverse_kinematics(motion.chain, motion.wrist[i]);
    if (!ik.is_success()) {
      out.status = StageStatus::kWristPointFailed;
      out.ik_status = ik.status;
      out.bad_vertex = i;
      out.bad_distance = ik.distance;
      return out;
    }
  }
  JointSamples& s = out.samples;
  s.points = std::move(polygon.points);
  s.vertex_index = std::move(polygon.vertex_index);
  const std::size_t n = s.points.size();
  s.psi_A.resize(n);
  s.psi_B.resize(n);
  s.psi_C.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const kinematics::TrIkSolutions ik = kinematics::solve_tr_inverse_kinematics(motion.chain, s.points[k]);
    if (!ik.is_success()) {
      out.status = StageStatus::kInverseKinematicsFailed;
      out.ik_status = ik.status;
      out.bad_point = k;
      out.bad_edge = edge_of(s.vertex_index, k);
      out.bad_distance = ik.distance;
      return out;
    }
    const kinematics::TrAngles& q = ik.branch(motion.branch);  // paper eq. 21
    s.psi_A[k] = q.psi_A;
    s.psi_B[k] = q.psi_B;
    s.psi_C[k] = q.psi_C;
  }
  unwrap_angles(s.psi_A);
  unwrap_angles(s.psi_B);
  unwrap_angles(s.psi_C);
  for (Joint j : {Joint::A, Joint::B, Joint::C}) {
    const std::vector<double>& psi = j == Joint::A ? s.psi_A : j == Joint::B ? s.psi_B : s.psi_C;
    for (std::size_t i = 1; i <= n; ++i) {  // along the path first, then the closing step P_n -> P_1
      const std::size_t k = i % n;
      const double step = k == 0 ? psi[0] - psi[n - 1] : psi[k] - psi[k - 1];
      if (std::abs(step) > kMaxJointStep) {
        out.status = StageStatus::kDiscontinuous;
        out.bad_point = k;
        out.bad_joint = j;
        out.bad_step = step;
        out.bad_edge = edge_of(s.vertex_index, k == 0 ? n - 1 : k);
        return out;
      }
    }
  }
  s.phi = crank_angles(static_cast<int>(n), motion.convention);  // paper eq. 22

  auto fit = [&](Joint j, std::span<const double> phi, std::span<const double> psi, int order,
                 FourierConvention convention) {
    FourierFitResult r = fit_fourier_series(phi, psi, order, convention);  // paper eq. 25
    if (!r.is_success()) {
      out.status = StageStatus::kFitFailed;
      out.fit_status = r.status;
      out.bad_joint = j;
      return false;
    }
    out.functions[j] = std::move(r.series);
    out.rms_residual[static_cast<std::size_t>(j)] = r.rms_residual;
    return true;
  };
  if (!fit(Joint::A, s.phi, s.psi_A, motion.orders.A, motion.convention)) return out;
  if (!fit(Joint::B, s.phi, s.psi_B, motion.orders.B, motion.convention)) return out;
  if (!fit(Joint::C, s.phi, s.psi_C, motion.orders.C, motion.convention)) return out;
  fit(Joint::D, motion.wrist_angle.phi, motion.wrist_angle.psi_D, motion.orders.D, FourierConvention::kPeriodic);
  return out;
}

std::vector<Eigen::Vector3d> regenerate_wrist_path(const kinematics::TrrChain& chain,
                                                   const JointFunctions& functions, std::size_t count) {
  std::vector<Eigen::Vector3d> path;
  path.reserve(count);
  for (std::size_t j = 0; j < count; ++j) {
    const double phi = 2 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(count);
    path.push_back(kinematics::wrist_position(
        chain, {functions.psi_A.value(phi), functions.psi_B.value(phi), functions.psi_C.value(phi)}));
  }
  return path;
}

std::vector<WingtipError> rigid_wingtip_errors(const Motion& motion, const JointFunctionFit& fit) {
  std::vector<WingtipError> errors;
  if (!fit.is_success() || motion.wingtip.size() != motion.wrist.size()) return errors;
  errors.reserve(motion.wingtip.size());
  for (std::size_t i = 0; i < motion.wingtip.size(); ++i) {
    const std::size_t k = fit.samples.vertex_index[i];
    const double psi_A = fit.samples.psi_A[k];
    const Eigen::Vector3d d = motion.wingtip[i] - motion.wrist[i];
    // The chain's plane holds the y-axis and the direction (cos psi_A, 0, -sin psi_A) (paper eq. 9-11).
    const Eigen::Vector3d in_plane(std::cos(psi_A), 0, -std::sin(psi_A));
    const Eigen::Vector3d normal(std::sin(psi_A), 0, std::cos(psi_A));
    WingtipError e;
    e.phi = fit.samples.phi[k];
    e.out_of_plane = std::abs(d.dot(normal));
    const double radial = std::hypot(d.dot(in_plane), d.y()) - motion.chain.l3;
    e.best_rigid = std::hypot(e.out_of_plane, radial);
    const JointFunctions& f = fit.functions;
    const kinematics::TrrAngles q{f.psi_A.value(e.phi), f.psi_B.value(e.phi), f.psi_C.value(e.phi),
                                  f.psi_D.value(e.phi)};
    e.fitted = (kinematics::wingtip_position(motion.chain, q) - motion.wingtip[i]).norm();
    errors.push_back(e);
  }
  return errors;
}

}  // namespace sixbar::trajectory
