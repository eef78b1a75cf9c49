#pragma once
// The Stephenson II six-bar function generator of the paper's Fig. 6: ground pivots A = 0 and B = 1, the
// input crank AC, the output link BDF, the coupler CGH and the binary links DG and FH. Points of the plane
// are complex numbers; the joints are given in the initial configuration (phi, psi) = (0, 0).
#include <array>
#include <complex>
#include <string>

namespace sixbar::mechanism {

using Complex = std::complex<double>;

// The unknowns of the synthesis equations, x = [C, D, F, G, H, Cb, Db, Fb, Gb, Hb] (docs/equations.md §2).
inline constexpr int kNumUnknowns = 10;
using Unknowns = std::array<Complex, kNumUnknowns>;

struct Linkage {
  Complex C, D, F, G, H;  // moving joints in the initial configuration, with A = 0 and B = 1

  static constexpr Complex A{0.0, 0.0};
  static constexpr Complex B{1.0, 0.0};

  // x with Cb = conj(C) and so on: the physical point of the general system.
  Unknowns unknowns() const;
};

// A solution x of the general system is physical when its barred half is the conjugate of the other half,
// |x_{k+5} - conj(x_k)| <= tolerance * (1 + |x_k|) for k = 0..4.
bool is_physical(const Unknowns& x, double tolerance = 1e-8);
// The linkage of a physical x (the mean of x_k and conj(x_{k+5}), which removes round-off asymmetry).
Linkage linkage_from_unknowns(const Unknowns& x);

// Where a linkage sits in the world: the similarity z -> A + (B - A) z maps the normalized linkage
// (A = 0, B = 1) onto the placed one. Scale, rotation and translation leave the input-output angles
// unchanged (paper §9).
struct Placement {
  Complex A{0.0, 0.0}, B{1.0, 0.0};

  Complex place(Complex z) const { return A + (B - A) * z; }
  Complex normalize(Complex w) const { return (w - A) / (B - A); }
};

// The joints of a placed linkage, in world coordinates.
struct PlacedLinkage {
  Complex A, B, C, D, F, G, H;
};

// Normalizes a placed linkage to A = 0, B = 1; `placement` receives the map back. A must differ from B.
Linkage normalize(const PlacedLinkage& placed, Placement* placement = nullptr);
PlacedLinkage place(const Linkage& linkage, const Placement& placement);

// The lengths of the 10 links and link sides, in units of |AB| = 1.
struct LinkLengths {
  double ground_AB = 1, crank_AC = 0;
  double output_BD = 0, output_BF = 0, output_DF = 0;  // ternary link BDF
  double coupler_CG = 0, coupler_CH = 0, coupler_GH = 0;  // ternary link CGH
  double dyad_DG = 0, dyad_FH = 0;

  std::array<double, 10> all() const;
  // Longest over shortest link length: a packaging measure (1 is best).
  double ratio() const;
};
LinkLengths link_lengths(const Linkage& linkage);

// Why a linkage cannot be a Stephenson II function generator: a zero-length link or side (coincident
// joints on one link), or a collinear ternary link. Lengths below `tolerance` (relative to |AB| = 1) and
// triangle heights below `tolerance` times the longest side count as degenerate. Empty when the linkage is
// fine, otherwise a sentence naming the link, e.g. "link BDF is collinear (B, D, F on one line)".
std::string degeneracy(const Linkage& linkage, double tolerance = 1e-9);

// The joints in a configuration with rotation operators Q (crank AC), R (coupler CGH), S (output BDF):
// C_j = Q C, D_j = B + S (D - B), F_j = B + S (F - B), G_j = C_j + R (G - C), H_j = C_j + R (H - C)
// (paper eq. 27-28).
Linkage moved(const Linkage& linkage, Complex Q, Complex R, Complex S);

}  // namespace sixbar::mechanism
