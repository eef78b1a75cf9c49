#pragma once
// The total-degree homotopy H(x, t) = (1 - t) F(x; p) + gamma t G(x), G_i(x) = x_i^{d_i} - 1 with d_i the
// degree of F_i (Bezout): its prod d_i start solutions are tuples of roots of unity, and for a generic
// complex gamma every isolated solution of F is the end of some path (the gamma trick: Morgan & Sommese
// 1989, docs/equations.md §7).
#include <cstddef>
#include <vector>

#include "homotopy/homotopy.h"
#include "homotopy/system.h"

namespace sixbar::homotopy {

class TotalDegreeHomotopy : public Homotopy {
 public:
  // Degrees come from target.degrees(). Throws std::invalid_argument when they are unknown or not positive,
  // when target_params has not target.num_parameters() finite entries, when gamma is zero or not finite,
  // or when the number of paths does not fit in std::size_t. The target must outlive this object.
  TotalDegreeHomotopy(const System& target, std::vector<Complex> target_params, Complex gamma);

  std::size_t num_paths() const { return num_paths_; }
  // The start solution of path `path` (0 <= path < num_paths()): x_i = exp(2 pi i k_i / d_i), with the k_i
  // the mixed-radix digits of `path`.
  void start_solution(std::size_t path, Complex* x) const;
  const std::vector<int>& degrees() const { return degrees_; }

  int num_variables() const override { return n_; }
  void evaluate(const Complex* x, Complex t, Complex* h, Complex* hx, Complex* ht) const override;
  void evaluate(const ComplexDD* x, ComplexDD t, ComplexDD* h, ComplexDD* hx, ComplexDD* ht) const override;

 private:
  template <class S>
  void evaluate_impl(const S* x, S t, S* h, S* hx, S* ht) const;

  const System& target_;
  int n_;
  std::vector<Complex> params_;
  std::vector<ComplexDD> params_dd_;
  Complex gamma_;
  std::vector<int> degrees_;
  std::size_t num_paths_ = 1;
};

}  // namespace sixbar::homotopy
