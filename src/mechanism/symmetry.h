#pragma once
// The symmetry group of the Stephenson II synthesis equations (docs/equations.md §3): the relabelling sigma
// (D <-> F and G <-> H) and the two Roberts-Chebyshev cognate maps kappa1 (keeps D) and kappa2 (keeps F)
// generate a group isomorphic to S3 that acts freely on solutions and leaves every E_j unchanged, for any
// parameters. An orbit has 6 members: 3 linkage geometries (the cognate triple) x 2 labellings.
// The maps act on the general complex x; the barred half uses lambda_b = (Cb - Gb) / (Hb - Gb).
#include <array>

#include "homotopy/group_action.h"
#include "mechanism/linkage.h"

namespace sixbar::mechanism {

// The symmetry group's order: an orbit has 6 members, 60 complex numbers row-major (docs/equations.md §3).
inline constexpr int kOrbitSize = 6;
inline constexpr int kOrbitValues = kOrbitSize * kNumUnknowns;
using Orbit = std::array<Unknowns, kOrbitSize>;

// sigma: (C, D, F, G, H) -> (C, F, D, H, G), both halves.
Unknowns sigma(const Unknowns& x);
// With lambda = (C - G) / (H - G) and O = D + lambda (F - D):
// kappa1: C' = C, D' = D, F' = O, G' = D + C - G, H' = C - (1 - lambda)(G - D).
Unknowns kappa1(const Unknowns& x);
// kappa2: C' = C, D' = O, F' = F, G' = C - lambda (H - F), H' = F + C - H.
Unknowns kappa2(const Unknowns& x);

// The orbit in a fixed order: [x, kappa1 x, kappa2 x, sigma x, sigma kappa1 x, sigma kappa2 x]. Member 0
// is x itself; members 0-2 are the cognate triple in x's labelling, 3-5 the same geometries relabelled.
Orbit orbit(const Unknowns& x);

// Tolerant lexicographic order on (Re x_0, Im x_0, Re x_1, ...): the first real coordinate where a and b
// differ by more than tolerance * (1 + |a_k| + |b_k|) decides. Orbit members differ by O(1) in D or F, so
// the choice does not flip under perturbations far below the tolerance (the shared C is never decisive).
bool canonical_less(const Unknowns& a, const Unknowns& b, double tolerance = 1e-6);
// Index of the canonical member (the smallest under canonical_less) of an orbit.
int canonical_index(const Orbit& members, double tolerance = 1e-6);
// The canonical representative of x's orbit: the same for every member of it.
Unknowns canonical(const Unknowns& x, double tolerance = 1e-6);

// The cognate triple of a physical linkage: [linkage, kappa1, kappa2], all with the same input-output
// function on every branch.
std::array<Linkage, 3> cognates(const Linkage& linkage);

// The group as a homotopy::GroupAction for monodromy and parameter homotopies: order 6, the members in
// the order of orbit(). orbit() returns false where H = G in either half (lambda undefined).
class StephensonGroupAction final : public homotopy::GroupAction {
 public:
  int order() const override { return kOrbitSize; }
  int num_variables() const override { return kNumUnknowns; }
  bool orbit(const homotopy::Complex* x, homotopy::Complex* out) const override;
};

}  // namespace sixbar::mechanism
