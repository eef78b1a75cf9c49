#pragma once
// The linear solve J dx = r inside the tracker, behind an interface so that a homotopy with structure (a
// block-arrow Jacobian solved by a Schur complement, say) can supply its own. The default is dense LU with
// partial pivoting. One solver object per Tracker: it owns its workspace and is never shared by threads.
#include <complex>
#include <memory>
#include <vector>

#include "homotopy/double_double.h"

namespace sixbar::homotopy {

template <class Scalar>
class LinearSolverT {
 public:
  virtual ~LinearSolverT() = default;
  // Factors the n x n column-major matrix a (the solver may copy it; a is not kept). Returns false when the
  // matrix is numerically singular (a zero pivot or a non-finite entry). No allocation.
  virtual bool factor(const Scalar* a) = 0;
  // b := A^{-1} b with the matrix of the last successful factor(). No allocation.
  virtual void solve(Scalar* b) const = 0;
};

using LinearSolver = LinearSolverT<std::complex<double>>;
using LinearSolverDD = LinearSolverT<ComplexDD>;

// Dense LU with partial pivoting (row interchanges), for any n.
template <class Scalar>
class DenseLU final : public LinearSolverT<Scalar> {
 public:
  explicit DenseLU(int n);
  bool factor(const Scalar* a) override;
  void solve(Scalar* b) const override;
  int size() const { return n_; }
  // Magnitudes of the largest and smallest pivot of the last factorization: a cheap conditioning hint.
  double pivot_ratio() const { return pivot_ratio_; }

 private:
  int n_;
  std::vector<Scalar> lu_;
  std::vector<int> pivot_;
  std::vector<Scalar> inv_diag_;
  double pivot_ratio_ = 0;
};

extern template class DenseLU<std::complex<double>>;
extern template class DenseLU<ComplexDD>;

// The 1-norm condition number max(1, ||A||_1) ||A^-1||_1 of the column-major matrix a (lu.size() square),
// factored by `lu` and its inverse's columns solved explicitly (`column`: lu.size() values of workspace);
// infinity where the factorization fails. The floor at 1 makes a tiny matrix (a 1 x 1 one at a double
// root, say) read as singular too. The tracker's refinement and synthesis' choice of cognate measure so.
template <class Scalar>
double condition_number(DenseLU<Scalar>& lu, const Scalar* a, Scalar* column);

}  // namespace sixbar::homotopy
