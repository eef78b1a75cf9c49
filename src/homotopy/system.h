#pragma once
// The system interface of the homotopy library: a square polynomial system F(x; p) with parameters,
// evaluated with its Jacobians in double or double-double precision. The library knows no mechanism;
// user systems (Bertini input files) and C++ systems (the Stephenson II equations) both plug in here.
#include <complex>
#include <string>
#include <vector>

#include "homotopy/complex_lanes.h"
#include "homotopy/double_double.h"

namespace sixbar::homotopy {

using Complex = std::complex<double>;

// F : C^n x C^m -> C^n. Implementations must be thread-safe for concurrent const calls and must not
// allocate in evaluate (per-thread scratch prepared once is fine).
class System {
 public:
  virtual ~System() = default;

  virtual int num_variables() const = 0;   // n, also the number of equations
  virtual int num_parameters() const = 0;  // m, 0 for a system without parameters
  virtual std::string name() const { return "system"; }
  // Total degree of each equation in x, for total-degree start systems; empty when unknown.
  virtual std::vector<int> degrees() const { return {}; }

  // f[i] = F_i(x; p). When jx is non-null, jx[i + n*k] = dF_i/dx_k (column-major n x n).
  // When jp is non-null, jp[i + n*l] = dF_i/dp_l (column-major n x m).
  virtual void evaluate(const Complex* x, const Complex* p, Complex* f, Complex* jx, Complex* jp) const = 0;
  virtual void evaluate(const ComplexDD* x, const ComplexDD* p, ComplexDD* f, ComplexDD* jx,
                        ComplexDD* jp) const = 0;

  // f, jx as above and, when fdp is non-null, the directional derivative fdp[i] = sum_l dF_i/dp_l dp[l]:
  // all a parameter homotopy needs for dH/dt. The default forms dF/dp in per-thread scratch; a system
  // with sparse dF/dp overrides these with the direct contraction.
  virtual void evaluate_directional(const Complex* x, const Complex* p, const Complex* dp, Complex* f, Complex* jx,
                                    Complex* fdp) const;
  virtual void evaluate_directional(const ComplexDD* x, const ComplexDD* p, const ComplexDD* dp, ComplexDD* f,
                                    ComplexDD* jx, ComplexDD* fdp) const;

  // Four points at once on the line p = a + tau d, point l at lane l of tau and of x (x[k] holds x_k of the
  // four): f[i], jx[i + n*k] = dF_i/dx_k when non-null (BatchLU's layout) and fd[i] = sum_l dF_i/dp_l d[l]
  // when non-null, each in lanes. For the lock-step tracker (homotopy/lockstep_tracker.h); a system
  // whose own version is cheaper than four calls of evaluate_directional says so in has_line_lanes().
  // The default makes those four calls.
  virtual bool has_line_lanes() const { return false; }
  virtual void evaluate_on_line(const ComplexLanes<4>* x, const Complex* a, const Complex* d,
                                const ComplexLanes<4>& tau, ComplexLanes<4>* f, ComplexLanes<4>* jx,
                                ComplexLanes<4>* fd) const;
};

}  // namespace sixbar::homotopy
