#pragma once
// The Stephenson II 11-position function generation system E_j = N_j Nb_j - Delta_j^2, j = 1..10
// (docs/equations.md §2), as a homotopy::System: 10 unknowns x = [C, D, F, G, H, Cb, Db, Fb, Gb, Hb] and 40
// parameters in the order Q_1..Q_10, S_1..S_10, Qb_1..Qb_10, Sb_1..Sb_10. Each equation has total degree 8.
#include <array>
#include <string>
#include <vector>

#include "homotopy/system.h"
#include "mechanism/linkage.h"

namespace sixbar::mechanism {

inline constexpr int kPositions = 10;        // displaced task positions j = 1..10
inline constexpr int kNumParameters = 40;

using Parameters = std::array<Complex, kNumParameters>;

// Index of each parameter in p.
constexpr int index_Q(int j) { return j - 1; }  // j = 1..10
constexpr int index_S(int j) { return kPositions + j - 1; }
constexpr int index_Qb(int j) { return 2 * kPositions + j - 1; }
constexpr int index_Sb(int j) { return 3 * kPositions + j - 1; }

class SynthesisSystem final : public homotopy::System {
 public:
  int num_variables() const override { return kNumUnknowns; }
  int num_parameters() const override { return kNumParameters; }
  std::string name() const override { return "stephenson2_eliminated"; }
  std::vector<int> degrees() const override { return std::vector<int>(kNumUnknowns, 8); }

  // F, dF/dx and dF/dp fused: one pass per equation; no allocation.
  void evaluate(const Complex* x, const Complex* p, Complex* f, Complex* jx, Complex* jp) const override;
  void evaluate(const homotopy::ComplexDD* x, const homotopy::ComplexDD* p, homotopy::ComplexDD* f,
                homotopy::ComplexDD* jx, homotopy::ComplexDD* jp) const override;
  // dF/dp is sparse (4 entries per row): the directional derivative is contracted directly.
  void evaluate_directional(const Complex* x, const Complex* p, const Complex* dp, Complex* f, Complex* jx,
                            Complex* fdp) const override;
  void evaluate_directional(const homotopy::ComplexDD* x, const homotopy::ComplexDD* p,
                            const homotopy::ComplexDD* dp, homotopy::ComplexDD* f, homotopy::ComplexDD* jx,
                            homotopy::ComplexDD* fdp) const override;
  // Four points on a line of p at once, in PairLanes (mechanism/stephenson_lanes.h).
  bool has_line_lanes() const override { return true; }
  void evaluate_on_line(const homotopy::ComplexLanes<4>* x, const Complex* a, const Complex* d,
                        const homotopy::ComplexLanes<4>& tau, homotopy::ComplexLanes<4>* f,
                        homotopy::ComplexLanes<4>* jx, homotopy::ComplexLanes<4>* fd) const override;
};

// Largest |E_j| over j, relative to the scale of the terms (|N Nb| + |Delta|^2), so that 1e-12 means "zero
// to round-off" whatever the size of the linkage.
double relative_residual(const Unknowns& x, const Parameters& p);

}  // namespace sixbar::mechanism
