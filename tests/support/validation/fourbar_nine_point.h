#pragma once
// Alt's nine-point path synthesis of four-bar linkages, the known benchmark for validating the homotopy
// engine (issue 5, item 4; docs/validation.md): every four-bar whose coupler point passes through nine
// given points. Wampler, Morgan & Sommese (1992) showed 8652 nonsingular solutions for generic points:
// 1442 triples of Roberts cognates, each with its two dyad labellings.
//
// Isotropic coordinates, the coupler point at the origin in the first position, P_j = P_0 + delta_j
// (j = 1..8). Dyad 1: ground pivot a, moving pivot x (both relative to P_0); dyad 2: b, y. The coupler
// turns by theta_j = 1 + gamma_j, thetab_j = 1 + gammab_j. Constant link lengths and thetab = 1 / theta:
//   dyad(x, a):  delta deltab + delta (xb - ab) + deltab (x - a) + gamma x (deltab - ab) + gammab xb (delta - a) = 0
//   dyad(y, b):  the same with y, b
//   unit:        gamma gammab + gamma + gammab = 0
// (the dyad equation is |delta + theta x - a|^2 = |x - a|^2 with gamma gammab replaced by -(gamma + gammab)).
// As in every isotropic formulation, the barred quantities are independent complex unknowns and
// parameters; a solution is physical when each barred value is the conjugate of its partner.
//
// Two forms of the same problem, with the same 8652 generic solutions:
//   NinePointSystem            24 unknowns [x, a, y, b, xb, ab, yb, bb, gamma_1..8, gammab_1..8];
//                              16 equations of degree 3 and 8 of degree 2 (the standard form).
//   NinePointEliminatedSystem  8 unknowns [x, a, y, b, xb, ab, yb, bb]: for each position the two dyad
//                              equations are linear in (gamma_j, gammab_j); Cramer's rule
//                              gamma = N / Delta, gammab = Nb / Delta in the unit equation gives
//                              E_j = N Nb + Delta (N + Nb), degree 7 (the form of WMS 1992).
// Parameters of both: [delta_1..delta_8, deltab_1..deltab_8].
#include <cstdint>
#include <string>
#include <vector>

#include "homotopy/system.h"

namespace sixbar::validation {

using homotopy::Complex;
using homotopy::ComplexDD;

inline constexpr int kNinePointPositions = 8;  // displaced positions j = 1..8
inline constexpr int kNinePointParameters = 16;
inline constexpr int kDyadUnknowns = 8;        // x, a, y, b and their barred partners
inline constexpr int kNinePointUnknowns = 24;

// Indices into the unknowns (the first 8 are shared by both forms) and the parameters.
enum DyadIndex { kX = 0, kA, kY, kB, kXb, kAb, kYb, kBb };
constexpr int index_gamma(int j) { return kDyadUnknowns + j - 1; }  // j = 1..8
constexpr int index_gammab(int j) { return kDyadUnknowns + kNinePointPositions + j - 1; }
constexpr int index_delta(int j) { return j - 1; }
constexpr int index_deltab(int j) { return kNinePointPositions + j - 1; }

class NinePointSystem final : public homotopy::System {
 public:
  int num_variables() const override { return kNinePointUnknowns; }
  int num_parameters() const override { return kNinePointParameters; }
  std::string name() const override { return "fourbar_nine_point"; }
  // Rows: dyad 1 for j = 1..8, dyad 2 for j = 1..8, unit for j = 1..8.
  std::vector<int> degrees() const override;
  void evaluate(const Complex* x, const Complex* p, Complex* f, Complex* jx, Complex* jp) const override;
  void evaluate(const ComplexDD* x, const ComplexDD* p, ComplexDD* f, ComplexDD* jx, ComplexDD* jp) const override;
};

class NinePointEliminatedSystem final : public homotopy::System {
 public:
  int num_variables() const override { return kDyadUnknowns; }
  int num_parameters() const override { return kNinePointParameters; }
  std::string name() const override { return "fourbar_nine_point_eliminated"; }
  std::vector<int> degrees() const override { return std::vector<int>(kDyadUnknowns, 7); }
  void evaluate(const Complex* x, const Complex* p, Complex* f, Complex* jx, Complex* jp) const override;
  void evaluate(const ComplexDD* x, const ComplexDD* p, ComplexDD* f, ComplexDD* jx, ComplexDD* jp) const override;
};

// Largest |F_i| over the equations of the 24-unknown form, each relative to the sum of the magnitudes of
// its terms, so that 1e-12 means "zero to round-off" at any scale.
double relative_residual(const Complex* x24, const Complex* p);
// The same for the eliminated form, E_j relative to a bound on its terms' magnitudes through N, Nb, Delta.
double relative_residual_eliminated(const Complex* x8, const Complex* p);

// The rotations of a dyad solution at parameters p: gamma_j, gammab_j solve the two dyad equations of
// position j (linear in them). Writes the 24 unknowns of the standard form. False where a 2x2 system is
// singular (Delta_j = 0).
bool lift_rotations(const Complex* x8, const Complex* p, Complex* x24);

// A start pair (docs/equations.md §7): random dyads and coupler rotations gamma_j (gammab_j from the unit
// equation), then for each position the displacement (delta_j, deltab_j) that solves both dyad equations:
// their difference is linear, which leaves a quadratic in delta_j. x is the 24-unknown solution (its
// first 8 entries solve the eliminated form at the same parameters).
struct NinePointStartPair {
  std::vector<Complex> x;           // 24
  std::vector<Complex> parameters;  // 16
};
NinePointStartPair random_nine_point_start_pair(std::uint64_t seed);

}  // namespace sixbar::validation
