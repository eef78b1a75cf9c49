#pragma once
// Real configurations refined on the loop equations themselves rather than on the sextic. With S = e^{i psi}
// and R = e^{i theta}, the two dyads close when
//   F1 = |b + R a|^2 - |f|^2 = 0,   F2 = |d + R c|^2 - |g|^2 = 0     (paper eq. 36-37; T, U then follow)
// (a, c, f, g, b, d of docs/mechanism.md). This 2 x 2 real system is regular where two configurations
// share psi but not the coupler angle (a crossing of two branches in the (phi, psi) plane), where the
// sextic has a double root and R = N / Delta is 0 / 0; it is singular only at turning points.
#include <array>

#include "mechanism/linkage.h"
#include "mechanism/position_analysis.h"

namespace sixbar::mechanism {

struct RealConfigurationResult {
  bool converged = false;
  Complex S, R;  // on the unit circle
};

// Newton's method on (F1, F2) in (psi, theta) from a start; converged when the residuals reach round-off
// (1e-13 relative, with a step below 1e-8 rad) or a step falls below 1e-9 rad (its square below
// round-off), within `max_iterations`.
// The rotations are kept as unit complex numbers (a step rotates them and renormalizes: no trigonometry).
RealConfigurationResult refine_real_configuration(const Linkage& linkage, Complex Q, Complex S, Complex R,
                                                  int max_iterations = 8);

// The coupler rotations that close each dyad alone at (Q, S) = (e^{i phi}, e^{i psi}): the two roots R
// of F1 = 0 with |R| = 1 (dyad C-G-D, [0] and [1]) and the two of F2 = 0 (dyad C-H-F, [2] and [3]); a
// configuration's R is a common root. Off the unit circle where a dyad cannot close.
std::array<Complex, 4> dyad_rotations(const Linkage& linkage, Complex Q, Complex S);

// The configuration (S, R, T, U) at unit S and R, is_real = true.
Configuration real_configuration(const Linkage& linkage, Complex Q, Complex S, Complex R);

}  // namespace sixbar::mechanism
