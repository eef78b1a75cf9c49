#include "homotopy/total_degree.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "homotopy/scalar.h"

namespace sixbar::homotopy {

TotalDegreeHomotopy::TotalDegreeHomotopy(const System& target, std::vector<Complex> target_params, Complex gamma)
    : target_(target), n_(target.num_variables()), params_(std::move(target_params)), gamma_(gamma),
      degrees_(target.degrees()) {
  if (static_cast<int>(degrees_.size()) != n_)
    throw std::invalid_argument("total-degree homotopy: the system '" + target.name() +
                                "' does not report the degree of each of its " + std::to_string(n_) +
                                " equations");
  if (static_cast<int>(params_.size()) != target.num_parameters())
    throw std::invalid_argument("total-degree homotopy: " + std::to_string(params_.size()) +
                                " parameters given, the system has " + std::to_string(target.num_parameters()));
  for (std::size_t l = 0; l < params_.size(); ++l)
    if (!is_finite(params_[l]))
      throw std::invalid_argument("total-degree homotopy: parameter " + std::to_string(l) + " is not finite");
  if (!is_finite(gamma) || gamma == Complex(0.0))
    throw std::invalid_argument("total-degree homotopy: gamma must be finite and nonzero");
  for (int i = 0; i < n_; ++i) {
    const int d = degrees_[i];
    if (d < 1)
      throw std::invalid_argument("total-degree homotopy: equation " + std::to_string(i) + " has degree " +
                                  std::to_string(d) + "; every equation needs degree at least 1");
    if (num_paths_ > std::numeric_limits<std::size_t>::max() / static_cast<std::size_t>(d))
      throw std::invalid_argument("total-degree homotopy: the Bezout number overflows");
    num_paths_ *= static_cast<std::size_t>(d);
  }
  params_dd_.assign(params_.begin(), params_.end());
}

void TotalDegreeHomotopy::start_solution(std::size_t path, Complex* x) const {
  for (int i = 0; i < n_; ++i) {
    const auto d = static_cast<std::size_t>(degrees_[i]);
    const std::size_t k = path % d;
    path /= d;
    const double angle = 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(d);
    x[i] = std::polar(1.0, angle);  // a root of x^d = 1
  }
}

template <class S>
void TotalDegreeHomotopy::evaluate_impl(const S* x, S t, S* h, S* hx, S* ht) const {
  const std::size_t n = n_;
  if constexpr (std::is_same_v<S, Complex>)
    target_.evaluate(x, params_.data(), h, hx, nullptr);
  else
    target_.evaluate(x, params_dd_.data(), h, hx, nullptr);
  const S one(1.0), g(gamma_);
  const S s = one - t, gt = g * t;
  if (hx)
    for (std::size_t k = 0; k < n * n; ++k) hx[k] *= s;
  for (std::size_t i = 0; i < n; ++i) {
    const int d = degrees_[i];
    S pw = one;  // x_i^(d-1)
    for (int e = 1; e < d; ++e) pw *= x[i];
    const S G = pw * x[i] - one;  // start system x_i^d - 1
    if (ht) ht[i] = g * G - h[i];  // d/dt of (1 - t) F + gamma t G
    h[i] = s * h[i] + gt * G;
    if (hx) hx[i + n * i] += gt * S(static_cast<double>(d)) * pw;
  }
}

void TotalDegreeHomotopy::evaluate(const Complex* x, Complex t, Complex* h, Complex* hx, Complex* ht) const {
  evaluate_impl(x, t, h, hx, ht);
}

void TotalDegreeHomotopy::evaluate(const ComplexDD* x, ComplexDD t, ComplexDD* h, ComplexDD* hx,
                                   ComplexDD* ht) const {
  evaluate_impl(x, t, h, hx, ht);
}

}  // namespace sixbar::homotopy
