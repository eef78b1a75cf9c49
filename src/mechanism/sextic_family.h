#pragma once
// The position sextic of one linkage over all crank angles: S^3 E(S) with Sb = 1/S, Q = e^{i phi},
// Qb = 1/Q has coefficients c_n(Q) = sum_{m=-3..3} a_{n,m} Q^m (E has degree 3 in (Q, S) and 3 in
// (Qb, Sb), docs/mechanism.md), so the 49 numbers a_{n,m} are computed once per linkage and the sextic at
// any crank angle costs 49 complex multiplications instead of 8 evaluations of E and a DFT. Its roots are
// continued from a nearby crank angle by Aberth's simultaneous iteration.
#include <array>

#include "mechanism/linkage.h"
#include "mechanism/position_analysis.h"

namespace sixbar::mechanism {

class SexticFamily {
 public:
  // From S^3 E sampled on the 8 x 8 grid of 8th roots of unity in (Q, S) and a 2-D inverse DFT (exact:
  // the degrees are at most 6 in S and span 7 in Q).
  explicit SexticFamily(const Linkage& linkage);
  Sextic at(double phi) const;
  Sextic at(Complex Q) const;  // |Q| = 1

 private:
  std::array<std::array<Complex, 7>, 7> a_{};  // a_[n][m + 3]
};

// Aberth-Ehrlich iteration for the 6 roots of a sextic of degree 6, started at `z` (e.g. the roots at a
// nearby crank angle). True when every root's last Newton correction w leaves an error |w|^2 / d below
// `tolerance` (d its distance to the nearest other root, both relative to 1 + |z|), or when the
// corrections stalled below 1e-7 at the round-off floor of a near-double root; false (z unspecified) when
// it did not converge.
bool aberth_roots(const Sextic& p, std::array<Complex, 6>& z, int max_iterations = 24,
                  double tolerance = 1e-13);

}  // namespace sixbar::mechanism
