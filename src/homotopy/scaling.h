#pragma once
// Scaling of equations and variables from the coefficients (docs/homotopy.md, "Scaling"), as PHCpack and
// Bertini do: F~_i(y) = 10^{e_i} F_i(D y), D = diag(10^{s_j}), with the integers e, s minimizing
//   sum over the terms c a^m of F_i of (log10 |c| + e_i + sum_j m_j s_j)^2,
// so that the scaled coefficients are near 1. pb601 has coefficients from 1 to 6.25e13 and roots from 1e-5
// to 26: unscaled, the target's dH/dt is 1e16 times the start system's and no path takes a first step.
#include <vector>

#include "homotopy/polynomial_system.h"
#include "homotopy/system.h"

namespace sixbar::homotopy {

struct SystemScaling {
  std::vector<double> equation;  // 10^{e_i}
  std::vector<double> variable;  // 10^{s_j}: x_j = variable[j] * y_j
  bool is_identity() const;
};

// The least-squares scaling of the terms (PolynomialSystem::term_magnitudes), exponents rounded to integers;
// the identity when there are no terms.
SystemScaling scaling_from_coefficients(const PolynomialSystem::TermMagnitudes& terms, int num_variables);

// F~(y) = E F(D y; p) in the scaled variables y (the target must outlive it).
class ScaledSystem : public System {
 public:
  ScaledSystem(const System& target, SystemScaling scaling);
  int num_variables() const override { return target_.num_variables(); }
  int num_parameters() const override { return target_.num_parameters(); }
  std::string name() const override { return target_.name(); }
  std::vector<int> degrees() const override { return target_.degrees(); }
  void evaluate(const Complex* y, const Complex* p, Complex* f, Complex* jx, Complex* jp) const override;
  void evaluate(const ComplexDD* y, const ComplexDD* p, ComplexDD* f, ComplexDD* jx, ComplexDD* jp) const override;
  const SystemScaling& scaling() const { return scaling_; }

 private:
  template <class S>
  void evaluate_impl(const S* y, const S* p, S* f, S* jx, S* jp) const;
  const System& target_;
  SystemScaling scaling_;
};

}  // namespace sixbar::homotopy
