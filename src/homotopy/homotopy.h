#pragma once
// A homotopy H(x, t): C^n x C -> C^n, tracked from t = 1 (start) to t = 0 (target). t is complex because
// the Cauchy endgame circles t = 0 (DESIGN.md §3).
#include <complex>
#include <memory>

#include "homotopy/double_double.h"
#include "homotopy/linear_solver.h"

namespace sixbar::homotopy {

using Complex = std::complex<double>;

class Homotopy {
 public:
  virtual ~Homotopy() = default;
  virtual int num_variables() const = 0;
  // h = H(x, t); hx (if non-null) = dH/dx, column-major n x n; ht (if non-null) = dH/dt.
  // Thread-safe for concurrent calls, no allocation.
  virtual void evaluate(const Complex* x, Complex t, Complex* h, Complex* hx, Complex* ht) const = 0;
  virtual void evaluate(const ComplexDD* x, ComplexDD t, ComplexDD* h, ComplexDD* hx, ComplexDD* ht) const = 0;

  // The hook for a structured solve of dH/dx dx = r: each Tracker asks for its own solver once, at
  // construction. The default is dense LU with partial pivoting.
  virtual std::unique_ptr<LinearSolver> make_linear_solver() const;
  virtual std::unique_ptr<LinearSolverDD> make_linear_solver_dd() const;
};

}  // namespace sixbar::homotopy
