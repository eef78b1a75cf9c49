#include "homotopy/projective_total_degree.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <type_traits>
#include <utility>

#include "homotopy/scalar.h"
#include "homotopy/solve.h"
#include "homotopy/total_degree.h"

namespace sixbar::homotopy {

ProjectiveTotalDegreeHomotopy::ProjectiveTotalDegreeHomotopy(const System& target, std::vector<Complex> target_params,
                                                             Complex gamma, std::uint64_t patch_seed)
    : target_(target), n_(target.num_variables()), params_(std::move(target_params)), gamma_(gamma) {
  const TotalDegreeHomotopy affine(target, params_, gamma);  // the same validation
  degrees_ = affine.degrees();
  num_paths_ = affine.num_paths();
  params_dd_.assign(params_.begin(), params_.end());
  patch_.resize(static_cast<std::size_t>(n_) + 1);
  for (std::size_t k = 0; k < patch_.size(); ++k) {
    const double u = static_cast<double>(path_seed(patch_seed, 2 * k) >> 11) * 0x1.0p-53;
    const double v = static_cast<double>(path_seed(patch_seed, 2 * k + 1) >> 11) * 0x1.0p-53;
    patch_[k] = std::polar(0.5 + v, 2 * std::numbers::pi * u);  // |a_k| in [0.5, 1.5): no coordinate neglected
  }
}

void ProjectiveTotalDegreeHomotopy::start_solution(std::size_t path, Complex* x) const {
  Complex dot = patch_[static_cast<std::size_t>(n_)];
  for (int i = 0; i < n_; ++i) {
    const auto d = static_cast<std::size_t>(degrees_[i]);
    const std::size_t k = path % d;
    path /= d;
    x[i] = std::polar(1.0, 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(d));
    dot += patch_[i] * x[i];
  }
  x[n_] = 1.0;
  for (int i = 0; i <= n_; ++i) x[i] /= dot;
}

template <class S>
void ProjectiveTotalDegreeHomotopy::evaluate_impl(const S* X, S t, S* h, S* hx, S* ht) const {
  const std::size_t n = n_, N = n + 1;
  // Per-thread scratch, grown once (evaluate must not allocate after warm-up).
  thread_local std::vector<S> scratch;
  if (scratch.size() < n * (n + 2)) scratch.resize(n * (n + 2));
  S *y = scratch.data(), *f = y + n, *jf = f + n;
  const S x0 = X[n];
  const S inv = S(1.0) / x0;
  for (std::size_t j = 0; j < n; ++j) y[j] = X[j] * inv;
  if constexpr (std::is_same_v<S, Complex>)
    target_.evaluate(y, params_.data(), f, hx ? jf : nullptr, nullptr);
  else
    target_.evaluate(y, params_dd_.data(), f, hx ? jf : nullptr, nullptr);
  const S one(1.0), g(gamma_);
  const S s = one - t, gt = g * t;
  for (std::size_t i = 0; i < n; ++i) {
    const int d = degrees_[i];
    S p0 = one, pi = one;  // x_0^(d-1), X_i^(d-1)
    for (int e = 1; e < d; ++e) p0 *= x0, pi *= X[i];
    const S Fh = p0 * x0 * f[i];       // x_0^d F_i(X / x_0)
    const S G = pi * X[i] - p0 * x0;   // X_i^d - x_0^d
    h[i] = s * Fh + gt * G;
    if (ht) ht[i] = g * G - Fh;
    if (hx) {
      S euler = S(static_cast<double>(d)) * f[i];  // d F_i - sum_j y_j dF_i/dy_j, from Euler's identity
      for (std::size_t j = 0; j < n; ++j) {
        const S dj = jf[i + n * j];
        euler -= y[j] * dj;
        hx[i + N * j] = s * p0 * dj;
      }
      hx[i + N * i] += gt * S(static_cast<double>(d)) * pi;
      hx[i + N * n] = s * p0 * euler - gt * S(static_cast<double>(d)) * p0;
    }
  }
  S patch = -one;
  for (std::size_t k = 0; k < N; ++k) {
    patch += S(patch_[k]) * X[k];
    if (hx) hx[n + N * k] = S(patch_[k]);
  }
  h[n] = patch;
  if (ht) ht[n] = S(0.0);
}

void ProjectiveTotalDegreeHomotopy::evaluate(const Complex* x, Complex t, Complex* h, Complex* hx, Complex* ht) const {
  evaluate_impl(x, t, h, hx, ht);
}

void ProjectiveTotalDegreeHomotopy::evaluate(const ComplexDD* x, ComplexDD t, ComplexDD* h, ComplexDD* hx,
                                             ComplexDD* ht) const {
  evaluate_impl(x, t, h, hx, ht);
}

bool ProjectiveTotalDegreeHomotopy::endpoint_condition(const Complex* X, double& condition) const {
  const std::size_t n = static_cast<std::size_t>(n_);
  thread_local std::vector<Complex> scratch;  // no allocation after warm-up
  thread_local std::unique_ptr<DenseLU<Complex>> lu;
  if (scratch.size() < n * (n + 3)) scratch.resize(n * (n + 3));
  if (!lu || lu->size() != n_) lu = std::make_unique<DenseLU<Complex>>(n_);
  Complex *x = scratch.data(), *f = x + n, *column = f + n, *jx = column + n;
  const Complex x0 = X[n];
  if (x0 == Complex(0.0)) return false;
  for (std::size_t i = 0; i < n; ++i) x[i] = X[i] / x0 * (original_ ? variable_scale_[i] : 1.0);
  (original_ ? original_ : &target_)->evaluate(x, params_.data(), f, jx, nullptr);
  condition = condition_number(*lu, jx, column);
  return true;
}

void ProjectiveTotalDegreeHomotopy::report_unscaled(const System& original, std::vector<double> variable_scale) {
  original_ = &original;
  variable_scale_ = std::move(variable_scale);
}

void ProjectiveTotalDegreeHomotopy::finish_endpoint(PathResult& r) const {
  if (static_cast<int>(r.x.size()) != n_ + 1) return;
  const Complex x0 = r.x[static_cast<std::size_t>(n_)];
  std::vector<Complex> x(static_cast<std::size_t>(n_));
  double largest = 0;
  for (int i = 0; i < n_; ++i) {
    x[i] = r.x[i] / x0;
    largest = std::max(largest, std::abs(x[i]));
  }
  const bool finite = x0 != Complex(0.0) && std::isfinite(largest);
  if (finite) {
    r.x = std::move(x);
  } else {
    r.x.resize(static_cast<std::size_t>(n_));  // the direction at infinity
  }
  if (r.code != PathCode::success && r.code != PathCode::singular) {
    if (original_ && finite)
      for (int i = 0; i < n_; ++i) r.x[i] *= variable_scale_[i];
    return;
  }
  if (!finite || largest > max_norm) {
    r.code = PathCode::at_infinity;
    return;
  }
  const System* reported = &target_;
  if (original_) {
    for (int i = 0; i < n_; ++i) r.x[i] *= variable_scale_[i];
    reported = original_;
  }
  std::vector<Complex> f(static_cast<std::size_t>(n_));
  reported->evaluate(r.x.data(), params_.data(), f.data(), nullptr, nullptr);
  r.residual = 0;
  for (const Complex& v : f) r.residual = std::max(r.residual, std::abs(v));
}

}  // namespace sixbar::homotopy
