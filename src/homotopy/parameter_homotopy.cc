#include "homotopy/parameter_homotopy.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "homotopy/scalar.h"

namespace sixbar::homotopy {
namespace {

void check_parameters(const std::vector<Complex>& p, int m, const char* which) {
  if (static_cast<int>(p.size()) != m)
    throw std::invalid_argument(std::string("parameter homotopy: ") + which + " has " + std::to_string(p.size()) +
                                " parameters, the system has " + std::to_string(m));
  for (std::size_t l = 0; l < p.size(); ++l)
    if (!is_finite(p[l]))
      throw std::invalid_argument(std::string("parameter homotopy: ") + which + " parameter " + std::to_string(l) +
                                  " is not finite");
}

// Per-thread scratch for p(t), sized once per thread (System::evaluate must not allocate and the homotopy
// is shared by the tracker threads).
template <class S>
S* scratch(std::size_t size) {
  thread_local std::vector<S> buffer;
  if (buffer.size() < size) buffer.resize(size);
  return buffer.data();
}

}  // namespace

ParameterHomotopy::ParameterHomotopy(const System& system, std::vector<Complex> p_start,
                                     std::vector<Complex> p_target, Complex gamma)
    : system_(system), n_(system.num_variables()), m_(system.num_parameters()) {
  check_parameters(p_start, m_, "p_start");
  check_parameters(p_target, m_, "p_target");
  if (!is_finite(gamma) || gamma == Complex(0.0))
    throw std::invalid_argument("parameter homotopy: gamma must be finite and nonzero");
  p_start_ = std::move(p_start);
  p_target_ = std::move(p_target);
  dp_.resize(m_);
  p_target_dd_.resize(m_);
  dp_dd_.resize(m_);
  set_parameters(p_start_.data(), p_target_.data(), gamma);
}

void ParameterHomotopy::set_parameters(const Complex* p_start, const Complex* p_target, Complex gamma) {
  for (int l = 0; l < m_; ++l) {
    p_start_[l] = p_start[l];
    p_target_[l] = p_target[l];
    dp_[l] = p_start[l] - p_target[l];
    p_target_dd_[l] = ComplexDD(p_target[l]);
    dp_dd_[l] = ComplexDD(p_start[l]) - ComplexDD(p_target[l]);  // exact to double-double
  }
  gamma_ = gamma;
}

void ParameterHomotopy::set_linear_solver_factory(SolverFactory factory, SolverFactoryDD factory_dd) {
  factory_ = std::move(factory);
  factory_dd_ = std::move(factory_dd);
}

std::unique_ptr<LinearSolver> ParameterHomotopy::make_linear_solver() const {
  return factory_ ? factory_(n_) : Homotopy::make_linear_solver();
}

std::unique_ptr<LinearSolverDD> ParameterHomotopy::make_linear_solver_dd() const {
  return factory_dd_ ? factory_dd_(n_) : Homotopy::make_linear_solver_dd();
}

template <class S>
void ParameterHomotopy::evaluate_impl(const S* x, S t, S* h, S* hx, S* ht) const {
  const std::size_t n = n_, m = m_;
  S* p = scratch<S>(m);
  const S one(1.0), g(gamma_);
  const S den = one + (g - one) * t;
  const S tau = g * t / den;  // the gamma trick, tau(1) = 1, tau(0) = 0
  const S* dp;
  if constexpr (std::is_same_v<S, Complex>) {
    for (std::size_t l = 0; l < m; ++l) p[l] = p_target_[l] + tau * dp_[l];
    dp = dp_.data();
  } else {
    for (std::size_t l = 0; l < m; ++l) p[l] = p_target_dd_[l] + tau * dp_dd_[l];
    dp = dp_dd_.data();
  }
  // dH/dt = dF/dp (p_start - p_target) dtau/dt, the directional derivative along the fixed segment.
  system_.evaluate_directional(x, p, dp, h, hx, ht);
  if (!ht) return;
  const S dtau = g / (den * den);
  for (std::size_t i = 0; i < n; ++i) ht[i] = ht[i] * dtau;
}

void ParameterHomotopy::evaluate_lanes(const ComplexLanes<4>* x, const ComplexLanes<4>& t, ComplexLanes<4>* h,
                                       ComplexLanes<4>* hx, ComplexLanes<4>* ht) const {
  using Lanes = ComplexLanes<4>;
  const Lanes one(1.0), g(gamma_);
  const Lanes inv_den = reciprocal(one + (g - one) * t);
  const Lanes tau = g * t * inv_den;
  system_.evaluate_on_line(x, p_target_.data(), dp_.data(), tau, h, hx, ht);
  if (!ht) return;
  const Lanes dtau = g * inv_den * inv_den;
  for (int i = 0; i < n_; ++i) ht[i] = ht[i] * dtau;
}

void ParameterHomotopy::evaluate(const Complex* x, Complex t, Complex* h, Complex* hx, Complex* ht) const {
  evaluate_impl(x, t, h, hx, ht);
}

void ParameterHomotopy::evaluate(const ComplexDD* x, ComplexDD t, ComplexDD* h, ComplexDD* hx,
                                 ComplexDD* ht) const {
  evaluate_impl(x, t, h, hx, ht);
}

}  // namespace sixbar::homotopy
