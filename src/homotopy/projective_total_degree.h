#pragma once
// The total-degree homotopy in projective space (docs/homotopy.md, "Projective total degree"): with
// X = (x_1..x_n, x_0) on the random patch a . X = 1,
//   H_i(X, t) = (1 - t) x_0^{d_i} F_i(x / x_0) + gamma t (x_i^{d_i} - x_0^{d_i}),   H_n = a . X - 1.
// In affine coordinates the start system's term gamma t G(x) ~ t |x|^d is still large at a root with
// |x| ~ 1e4 when t is 1e-13, so such a path reaches its root only at t ~ 1e-30 and looks divergent until
// then (cassou); on the patch target and start terms are of the same size everywhere, and a large root is a
// point with a small x_0, reached like any other. Paths to infinity end at x_0 = 0.
#include <cstddef>
#include <vector>

#include "homotopy/homotopy.h"
#include "homotopy/system.h"

namespace sixbar::homotopy {

class ProjectiveTotalDegreeHomotopy : public Homotopy {
 public:
  // As TotalDegreeHomotopy (same checks, same exceptions); the patch's coefficients are drawn from
  // patch_seed. The target must outlive this object.
  ProjectiveTotalDegreeHomotopy(const System& target, std::vector<Complex> target_params, Complex gamma,
                                std::uint64_t patch_seed);

  std::size_t num_paths() const { return num_paths_; }
  // The start solution of path `path`: the affine roots of unity of TotalDegreeHomotopy, (z, 1) scaled onto
  // the patch (n + 1 values).
  void start_solution(std::size_t path, Complex* x) const;
  const std::vector<int>& degrees() const { return degrees_; }

  int num_variables() const override { return n_ + 1; }
  void evaluate(const Complex* x, Complex t, Complex* h, Complex* hx, Complex* ht) const override;
  void evaluate(const ComplexDD* x, ComplexDD t, ComplexDD* h, ComplexDD* hx, ComplexDD* ht) const override;
  int homogenizing_coordinate() const override { return n_; }
  int num_target_variables() const override { return n_; }
  // x = X / x_0; an endpoint with max |x_i| above max_norm (or x_0 = 0) is at infinity. A finite endpoint's
  // residual becomes max_i |F_i(x)| (condition: endpoint_condition).
  void finish_endpoint(PathResult& result) const override;
  // The 1-norm condition number of dF/dx at x = X / x_0 in the reported variables: the patch's own
  // Jacobian carries factors x_0^{d_i - 1} and reads cassou's roots at |x| ~ 47 as condition 1e15-1e20.
  bool endpoint_condition(const Complex* x, double& condition) const override;

  // Endpoints reported as x_j = variable_scale[j] y_j, residuals of `original` (the target is its
  // homotopy/scaling.h ScaledSystem); the at-infinity test stays on y. `original` must outlive this.
  void report_unscaled(const System& original, std::vector<double> variable_scale);

  static constexpr double max_norm = 1e10;

 private:
  template <class S>
  void evaluate_impl(const S* x, S t, S* h, S* hx, S* ht) const;

  const System& target_;
  int n_;
  std::vector<Complex> params_;
  std::vector<ComplexDD> params_dd_;
  Complex gamma_;
  std::vector<int> degrees_;
  std::vector<Complex> patch_;  // a, n + 1 coefficients
  const System* original_ = nullptr;
  std::vector<double> variable_scale_;
  std::size_t num_paths_ = 1;
};

}  // namespace sixbar::homotopy
