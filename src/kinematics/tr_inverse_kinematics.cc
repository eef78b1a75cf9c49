#include "kinematics/tr_inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sixbar::kinematics {
namespace {

double wrap_to_pi(double angle) {
  constexpr double two_pi = 2 * std::numbers::pi;
  double r = std::remainder(angle, two_pi);  // in [-pi, pi]
  return r <= -std::numbers::pi ? r + two_pi : r;
}

}  // namespace

TrIkSolutions solve_tr_inverse_kinematics(const TrrChain& chain, const Eigen::Vector3d& P) {
  TrIkSolutions out;
  const double l1 = chain.l1, l2 = chain.l2;
  const double rho = std::hypot(P.x(), P.z());  // sqrt(P_x^2 + P_z^2) = P_x sec psi_A, paper eq. 16
  out.distance = P.norm();
  // Relative tolerances: points within rounding of the y-axis or of the reach shell's surfaces.
  constexpr double kEps = 1e-12;
  const double scale = l1 + l2;
  if (rho <= kEps * scale) {
    out.status = IkStatus::kOnYAxis;
    return out;
  }
  if (out.distance > chain.max_reach() * (1 + kEps) || out.distance < chain.min_reach() - kEps * scale) {
    out.status = IkStatus::kOutOfReach;
    return out;
  }
  const double psi_A = std::atan2(-P.z(), P.x());  // paper eq. 12, quadrant-correct
  const double A = 2 * l1 * rho;                   // paper eq. 17-18
  const double B = 2 * P.y() * l1;
  const double C = -P.squaredNorm() - l1 * l1 + l2 * l2;
  const double base = std::atan2(B, A);  // paper eq. 19, arctan(B/A) quadrant-correct
  const double spread = std::acos(std::clamp(-C / std::hypot(A, B), -1.0, 1.0));
  auto configuration = [&](double psi_B) {
    psi_B = wrap_to_pi(psi_B);
    const double psi_C = std::atan2(P.y() - l1 * std::sin(psi_B), rho - l1 * std::cos(psi_B));  // paper eq. 20
    return TrAngles{psi_A, psi_B, psi_C};
  };
  out.plus = configuration(base + spread);
  out.minus = configuration(base - spread);
  return out;
}

}  // namespace sixbar::kinematics
