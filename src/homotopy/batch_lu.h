#pragma once
// Four dense LU factorizations with partial pivoting side by side, one matrix per lane of
// ComplexLanes<4>: a 10 x 10 complex factorization is bound by the latency of its dependent updates,
// and four independent ones fill the pipeline (a factorization 0.26 against DenseLU's 0.49 us a matrix,
// a solve 0.06 against 0.20 us; docs/benchmarks.md, "Ninth session"). Every lane does DenseLU's arithmetic in DenseLU's order, with
// its own pivots, so its factors and solutions are DenseLU's bit for bit (tests/homotopy/batch_lu_test).
#include <array>
#include <complex>
#include <vector>

#include "homotopy/complex_lanes.h"

namespace sixbar::homotopy {

class BatchLU {
 public:
  static constexpr int kLanes = 4;
  explicit BatchLU(int n);
  int size() const { return n_; }
  // Copies the n x n column-major matrix a into lane `lane`.
  void load(int lane, const std::complex<double>* a);
  // The matrix the next factor() works on, column-major in lanes (entry (i, j) at [i + n j]), to be
  // written in place (Homotopy::evaluate_lanes writes its Jacobian here); after factor() it holds the
  // factors.
  ComplexLanes<kLanes>* matrix() { return lu_.data(); }
  // Factors the lanes whose bit is set in `lanes` (the others are left as the identity); returns the
  // bits of those that succeeded (DenseLU::factor's test: every pivot nonzero and finite).
  unsigned factor(unsigned lanes);
  // b := A^{-1} b for every lane at once: lane l of b (n entries) with lane l's last factorization.
  // Lanes whose factorization failed give meaningless values (and leave the others alone).
  void solve(ComplexLanes<kLanes>* b) const;

 private:
  using Lanes = ComplexLanes<kLanes>;
  int n_;
  std::vector<Lanes> lu_;  // column-major, lu_[i + n j]
  std::vector<Lanes> inv_diag_;
  std::array<std::vector<int>, kLanes> pivot_;
};

}  // namespace sixbar::homotopy
