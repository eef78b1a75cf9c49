#pragma once
// The symmetry group of the nine-point problem (fourbar_nine_point.h; docs/validation.md): the dyad swap
// sigma and the Roberts-Chebyshev cognate map rho of order 3 generate a group of order 6 acting freely on
// the solutions: an orbit is one cognate triple of four-bars, each with its two dyad labellings.
//
// rho, derived in docs/validation.md: the cognate that keeps dyad 1's ground pivot a has the crank
// a - x (parallel to the coupler side x), rotating with the coupler, and the third ground pivot
// O = (b x - a y) / (x - y) with the moving pivot y (x - a) / (x - y). Labelled with the O dyad first:
//   rho(x, a, y, b) = (y (x - a) / (x - y), (b x - a y) / (x - y), a - x, a),
// the barred half by the same formula. rho^3 is the identity (the triple is visited in turn, each time
// keeping the ground pivot of dyad 1). The new coupler turns as the old crank of dyad 1:
//   gamma'_j = (delta_j + gamma_j x) / (x - a),   gammab'_j = (deltab_j + gammab_j xb) / (xb - ab),
// which depends on the displacements: on the 24-unknown form the cognate maps are maps of each fibre,
// not of the unknowns alone, so a GroupAction (which must not depend on the parameters) for that form
// has only the swap. On the eliminated form (dyads only) the whole group is parameter-free.
#include "homotopy/group_action.h"
#include "support/validation/fourbar_nine_point.h"

namespace sixbar::validation {

// sigma on the 8 dyad unknowns: (x, a) <-> (y, b) in both halves.
void swap_dyads(const Complex* x8, Complex* out8);
// rho on the 8 dyad unknowns; false where x = y in either half (the map is undefined).
bool roberts_cognate(const Complex* x8, Complex* out8);

// The whole orbit of a 24-unknown solution at parameters p, in the order
// [x, rho x, rho^2 x, sigma x, sigma rho x, sigma rho^2 x]; false where a map is undefined
// (x = y or x = a in either half of a member).
bool nine_point_orbit(const Complex* x24, const Complex* p, Complex* out /* 6 x 24 */);

// The group of order 6 on the eliminated form, members in the order of nine_point_orbit.
class CognateGroupAction final : public homotopy::GroupAction {
 public:
  int order() const override { return 6; }
  int num_variables() const override { return kDyadUnknowns; }
  bool orbit(const Complex* x, Complex* out) const override;
};

// The dyad swap alone on the 24-unknown form (the rotations are shared by both dyads): order 2.
class DyadSwapAction final : public homotopy::GroupAction {
 public:
  int order() const override { return 2; }
  int num_variables() const override { return kNinePointUnknowns; }
  bool orbit(const Complex* x, Complex* out) const override;
};

}  // namespace sixbar::validation
