#pragma once
// A homotopy H(x, t): C^n x C -> C^n, tracked from t = 1 (start) to t = 0 (target). t is complex because
// the Cauchy endgame circles t = 0 (Morgan, Sommese & Wampler 1992; docs/equations.md §7).
#include <complex>
#include <memory>

#include "homotopy/complex_lanes.h"
#include "homotopy/double_double.h"
#include "homotopy/linear_solver.h"
#include "homotopy/path_result.h"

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

  // Four points at once, point l at lane l of x (x[k] holds x_k of the four) and of t: h, hx (column-major,
  // BatchLU's layout) and ht as above, each in lanes, for the lock-step tracker
  // (homotopy/lockstep_tracker.h). has_lanes() says whether this is cheaper than four evaluate calls,
  // which the default makes.
  virtual bool has_lanes() const { return false; }
  virtual void evaluate_lanes(const ComplexLanes<4>* x, const ComplexLanes<4>& t, ComplexLanes<4>* h,
                              ComplexLanes<4>* hx, ComplexLanes<4>* ht) const;

  // The hook for a structured solve of dH/dx dx = r: each Tracker asks for its own solver once, at
  // construction. The default is dense LU with partial pivoting.
  virtual std::unique_ptr<LinearSolver> make_linear_solver() const;
  virtual std::unique_ptr<LinearSolverDD> make_linear_solver_dd() const;

  // Projective homotopies (homotopy/projective_total_degree.h) track homogeneous coordinates on a patch:
  // the index of the homogenizing coordinate x_0 (-1: affine). The endgame's tests for divergence then
  // look at the affine coordinates x_i / x_0.
  virtual int homogenizing_coordinate() const { return -1; }
  // The coordinates an endpoint is reported in (the target's variables) and the conversion of a tracked
  // endpoint to them, called by track_paths on every path before it is counted (default: no change).
  virtual int num_target_variables() const { return num_variables(); }
  virtual void finish_endpoint(PathResult& result) const { (void)result; }
  // Where an endpoint's condition number is not that of dH/dx (projective: the target's affine Jacobian in
  // its own variables, as for an affine homotopy), sets `condition` and returns true.
  virtual bool endpoint_condition(const Complex* x, double& condition) const {
    (void)x, (void)condition;
    return false;
  }
};

}  // namespace sixbar::homotopy
