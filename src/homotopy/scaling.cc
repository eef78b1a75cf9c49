#include "homotopy/scaling.h"

#include <cmath>
#include <type_traits>
#include <utility>

#include <Eigen/Dense>

namespace sixbar::homotopy {

bool SystemScaling::is_identity() const {
  for (double v : equation)
    if (v != 1.0) return false;
  for (double v : variable)
    if (v != 1.0) return false;
  return true;
}

SystemScaling scaling_from_coefficients(const PolynomialSystem::TermMagnitudes& terms, int n) {
  SystemScaling s;
  s.equation.assign(static_cast<std::size_t>(n), 1.0);
  s.variable.assign(static_cast<std::size_t>(n), 1.0);
  if (static_cast<int>(terms.size()) != n) return s;
  // Normal equations of the least squares in (e, s), with a small ridge: the problem is singular along
  // e_i -> e_i - d_i c, s -> s + c (homogeneous equations), and the ridge picks the smallest exponents.
  const int u = 2 * n;
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(u, u) * 1e-3;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(u);
  Eigen::VectorXd row(u);
  for (int i = 0; i < n; ++i)
    for (const auto& [monomial, magnitude] : terms[static_cast<std::size_t>(i)]) {
      row.setZero();
      row(i) = 1;
      for (int j = 0; j < n && j < static_cast<int>(monomial.size()); ++j) row(n + j) = monomial[j];
      A += row * row.transpose();
      b -= magnitude * row;
    }
  const Eigen::VectorXd z = A.ldlt().solve(b);
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(z(i)) || !std::isfinite(z(n + i))) return SystemScaling{std::vector<double>(n, 1.0),
                                                                               std::vector<double>(n, 1.0)};
    s.equation[i] = std::pow(10.0, std::round(z(i)));
    s.variable[i] = std::pow(10.0, std::round(z(n + i)));
  }
  return s;
}

ScaledSystem::ScaledSystem(const System& target, SystemScaling scaling) : target_(target), scaling_(std::move(scaling)) {}

template <class S>
void ScaledSystem::evaluate_impl(const S* y, const S* p, S* f, S* jx, S* jp) const {
  const std::size_t n = static_cast<std::size_t>(num_variables()), m = static_cast<std::size_t>(num_parameters());
  thread_local std::vector<S> scratch;  // evaluate must not allocate after warm-up
  if (scratch.size() < n) scratch.resize(n);
  for (std::size_t j = 0; j < n; ++j) scratch[j] = y[j] * S(scaling_.variable[j]);
  target_.evaluate(scratch.data(), p, f, jx, jp);
  for (std::size_t i = 0; i < n; ++i) {
    const S e(scaling_.equation[i]);
    f[i] *= e;
    if (jx)
      for (std::size_t j = 0; j < n; ++j) jx[i + n * j] *= e * S(scaling_.variable[j]);
    if (jp)
      for (std::size_t l = 0; l < m; ++l) jp[i + n * l] *= e;
  }
}

void ScaledSystem::evaluate(const Complex* y, const Complex* p, Complex* f, Complex* jx, Complex* jp) const {
  evaluate_impl(y, p, f, jx, jp);
}

void ScaledSystem::evaluate(const ComplexDD* y, const ComplexDD* p, ComplexDD* f, ComplexDD* jx, ComplexDD* jp) const {
  evaluate_impl(y, p, f, jx, jp);
}

}  // namespace sixbar::homotopy
