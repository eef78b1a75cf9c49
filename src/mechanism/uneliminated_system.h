#pragma once
// The uneliminated Stephenson II synthesis system (paper eq. 27-34): 70 quadratic equations in 70 unknowns,
// the 10 shared joint coordinates and 6 private rotation operators per task position,
//   y = [C, D, F, G, H, Cb, Db, Fb, Gb, Hb,  R_1, Rb_1, T_1, Tb_1, U_1, Ub_1,  ...,  R_10, ..., Ub_10],
// with the same 40 parameters as SynthesisSystem (Q_1..Q_10, S_1..S_10, Qb_1..Qb_10, Sb_1..Sb_10).
// Equations 7(j-1) .. 7(j-1)+6 belong to position j: eq. 27, 28, 29, 30 (A = 0, B = 1), then
// R_j Rb_j - 1, T_j Tb_j - 1, U_j Ub_j - 1 (eq. 32-34). The Jacobian is block-arrow: each position's
// 7 rows touch its 6 private columns and the 10 shared ones, so BlockArrowSolver eliminates the private
// unknowns block by block and solves a 10 x 10 Schur complement (docs/equations.md §7).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "homotopy/linear_solver.h"
#include "homotopy/system.h"
#include "mechanism/synthesis_system.h"

namespace sixbar::mechanism {

inline constexpr int kUneliminatedSize = 70;

class UneliminatedSystem final : public homotopy::System {
 public:
  int num_variables() const override { return kUneliminatedSize; }
  int num_parameters() const override { return kNumParameters; }
  std::string name() const override { return "stephenson2_uneliminated"; }
  std::vector<int> degrees() const override { return std::vector<int>(kUneliminatedSize, 2); }

  void evaluate(const Complex* y, const Complex* p, Complex* f, Complex* jy, Complex* jp) const override;
  void evaluate(const homotopy::ComplexDD* y, const homotopy::ComplexDD* p, homotopy::ComplexDD* f,
                homotopy::ComplexDD* jy, homotopy::ComplexDD* jp) const override;
};

// The full unknowns of a solution x of the eliminated system: R_j = N_j / Delta_j, Rb_j = Nb_j / Delta_j,
// T_j = (b_j + R_j a) / f, Tb_j = (bb_j + Rb_j ab) / fb, U_j = (d_j + R_j c) / g, Ub_j likewise.
std::vector<Complex> lift_unknowns(const Unknowns& x, const Parameters& p);
// The joint coordinates of y (its first 10 entries).
Unknowns project_unknowns(const Complex* y);

// Solves the 70 x 70 block-arrow Jacobian: Gaussian elimination with partial pivoting of each position's
// 7 x 6 private block (its last row becomes one equation in the shared unknowns), LU of the resulting
// 10 x 10 Schur complement, back substitution. About 10 x (7 x 6 x 16) + 10^3 / 3 operations instead of
// 70^3 / 3 for dense LU. No allocation after construction.
template <class Scalar>
class BlockArrowSolver final : public homotopy::LinearSolverT<Scalar> {
 public:
  BlockArrowSolver();
  bool factor(const Scalar* a) override;
  void solve(Scalar* b) const override;

 private:
  static constexpr int kRows = 7, kPrivate = 6, kShared = kNumUnknowns, kCols = kPrivate + kShared;
  std::array<std::array<Scalar, kRows * kCols>, kPositions> blocks_;  // row-major 7 x 16, eliminated
  std::array<std::array<int, kPrivate>, kPositions> pivots_;
  homotopy::DenseLU<Scalar> schur_;
  std::array<Scalar, kShared * kShared> schur_matrix_;
  mutable std::array<Scalar, kUneliminatedSize> work_;
};

extern template class BlockArrowSolver<Complex>;
extern template class BlockArrowSolver<homotopy::ComplexDD>;

}  // namespace sixbar::mechanism
