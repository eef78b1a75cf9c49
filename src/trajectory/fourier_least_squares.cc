#include "trajectory/fourier_least_squares.h"

#include <cmath>
#include <vector>

#include <Eigen/Dense>

namespace sixbar::trajectory {
namespace {

// Row j of the design matrix: 1, cos phi, sin phi, cos 2 phi, sin 2 phi, ...
Eigen::MatrixXd design_matrix(std::span<const double> phi, int order) {
  const auto n = static_cast<Eigen::Index>(phi.size());
  Eigen::MatrixXd A(n, 2 * order + 1);
  for (Eigen::Index j = 0; j < n; ++j) {
    A(j, 0) = 1;
    for (int m = 1; m <= order; ++m) {
      A(j, 2 * m - 1) = std::cos(m * phi[static_cast<std::size_t>(j)]);
      A(j, 2 * m) = std::sin(m * phi[static_cast<std::size_t>(j)]);
    }
  }
  return A;
}

// The interpolant of least bending: minimize c^T W c subject to A c = psi, W = diag(0, 1, 1, 16, 16, ..., m^4)
// (the integral of f''^2 is pi sum m^4 (a_m^2 + b_m^2)), by its KKT system; false when it is singular.
bool smoothest_interpolant(const Eigen::MatrixXd& A, const Eigen::VectorXd& psi, Eigen::VectorXd& c) {
  const Eigen::Index n = A.rows(), p = A.cols();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(p + n, p + n);
  for (Eigen::Index i = 1; i < p; ++i) K(i, i) = std::pow(static_cast<double>((i + 1) / 2), 4);
  K.topRightCorner(p, n) = A.transpose();
  K.bottomLeftCorner(n, p) = A;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(p + n);
  rhs.tail(n) = psi;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(K);
  if (qr.rank() < p + n) return false;
  c = qr.solve(rhs).head(p);
  return true;
}

}  // namespace

FourierLeastSquaresResult fit_fourier_least_squares(std::span<const double> phi, std::span<const double> psi,
                                                    int order) {
  FourierLeastSquaresResult out;
  const std::size_t n = psi.size();
  if (order < 0) out.status = FitStatus::kBadOrder;
  else if (phi.size() != n) out.status = FitStatus::kSizeMismatch;
  else if (n == 0) out.status = FitStatus::kTooFewSamples;
  for (std::size_t j = 0; out.is_success() && j < n; ++j)
    if (!std::isfinite(phi[j]) || !std::isfinite(psi[j])) out.status = FitStatus::kNonFinite;
  if (!out.is_success()) return out;

  const Eigen::MatrixXd A = design_matrix(phi, order);
  const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(psi.data(), static_cast<Eigen::Index>(n));
  Eigen::VectorXd c;
  out.interpolates = A.rows() < A.cols();
  if (out.interpolates) {
    if (!smoothest_interpolant(A, b, c)) out.status = FitStatus::kTooFewSamples;
  } else {
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    if (qr.rank() < A.cols()) out.status = FitStatus::kTooFewSamples;
    else c = qr.solve(b);
  }
  if (!out.is_success()) return out;

  std::vector<double> a(static_cast<std::size_t>(order)), s(static_cast<std::size_t>(order));
  for (int m = 1; m <= order; ++m) {
    a[static_cast<std::size_t>(m - 1)] = c(2 * m - 1);
    s[static_cast<std::size_t>(m - 1)] = c(2 * m);
  }
  out.series = FourierSeries(c(0), std::move(a), std::move(s));
  out.rms_residual = std::sqrt((A * c - b).squaredNorm() / static_cast<double>(n));
  return out;
}

}  // namespace sixbar::trajectory
