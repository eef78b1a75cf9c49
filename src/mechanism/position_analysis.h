#pragma once
// Position analysis of a Stephenson II function generator: for a crank angle phi, the output angles psi
// are the roots of a sextic in S = e^{i psi} (docs/equations.md §4). Each root gives the coupler rotation R from
// eq. 38 and the dyad rotations T = (b + R a) / f, U = (d + R c) / g; up to 6 assembly configurations.
#include <array>

#include "mechanism/linkage.h"

namespace sixbar::mechanism {

// S^3 E(S) with Sb = 1/S, Q = e^{i phi}, Qb = e^{-i phi}: coefficients c[0] + c[1] S + ... + c[6] S^6.
struct Sextic {
  std::array<Complex, 7> c{};
  int degree() const;  // the largest n with c[n] != 0, -1 for the zero polynomial
  Complex operator()(Complex S) const;
};

// The sextic at crank angle phi. Built by sampling S^3 E at the 8th roots of unity and an inverse DFT,
// which is exact for a degree-6 polynomial and as well conditioned as the samples.
Sextic position_sextic(const Linkage& linkage, double phi);

// One assembly configuration at a crank angle: rotation operators of the output (S), the coupler (R) and
// the dyads DG (T) and FH (U) relative to the initial configuration (paper eq. 27-31).
struct Configuration {
  Complex S, R, T, U;
  bool is_real = false;  // |S| = 1 within the tolerance of PositionOptions (then |R| = |T| = |U| = 1)
  double psi() const;    // arg S in (-pi, pi]
};

struct PositionOptions {
  double real_tolerance = 1e-6;     // how far | |S| - 1 | etc. may be from zero for a real configuration
  double leading_tolerance = 1e-13;  // coefficients below this times the largest count as zero
};

struct Positions {
  int count = 0;  // number of finite configurations (6 for a generic crank angle)
  std::array<Configuration, 6> configurations{};
  int real_count() const;
};

// The finite non-zero roots of a sextic (companion-matrix eigenvalues, each polished by two Newton steps
// on the sextic) into roots[0..n), n returned; coefficients below leading_tolerance times the largest
// count as zero, so a degree drop loses roots at infinity and a vanishing c[0] roots at S = 0.
int sextic_roots(const Sextic& p, std::array<Complex, 6>& roots, const PositionOptions& options = {});

// All configurations at crank angle phi, real ones first, each sorted by psi; complex ones after. Real
// roots are snapped onto the unit circle and polished by Newton's method on E(psi).
Positions solve_positions(const Linkage& linkage, double phi, const PositionOptions& options = {});

// The configuration that belongs to a given output rotation S (a root of the sextic): R, T and U from
// eq. 38 and 27-28. is_real is set with `real_tolerance` on | |S| - 1 |.
Configuration configuration_at(const Linkage& linkage, double phi, Complex S, double real_tolerance = 1e-6);

// The residual of the loop equations (paper eq. 27-28) in a configuration, for checks.
double loop_residual(const Linkage& linkage, double phi, const Configuration& configuration);

}  // namespace sixbar::mechanism
