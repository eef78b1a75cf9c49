#pragma once
// The motion of a cognate read off the motion of the linkage it is an image of: the group maps of
// mechanism/symmetry.h (sigma, kappa1, kappa2) are geometric and keep A = 0 and B = 1, and the coupler's
// ratio lambda = (C - G) / (H - G) is rigid, so the map applied to the moved joints of a linkage gives the
// moved joints of its image at the same (phi, psi) (docs/candidates.md, "Analysis of every candidate").
#include "mechanism/linkage.h"

namespace sixbar::candidates {

// One element of the orbit, in the order of mechanism::orbit: 0 the identity, 1 kappa1, 2 kappa2,
// 3 sigma, 4 sigma kappa1, 5 sigma kappa2.
class CognateMap {
 public:
  CognateMap(const mechanism::Linkage& base, int element);
  int element() const { return element_; }
  // The image's joints when the base's joints are `moved` (any configuration of the base).
  mechanism::Linkage operator()(const mechanism::Linkage& moved) const;

 private:
  int element_ = 0;
  mechanism::Complex lambda_;  // (C - G) / (H - G) of the base, the same in every configuration
};

// The orbit element g with g(base) = member to within `tolerance` (relative, per coordinate, as the
// candidate set matches solutions), or -1 when the member is no image of the base.
int orbit_element(const mechanism::Linkage& base, const mechanism::Linkage& member, double tolerance);

}  // namespace sixbar::candidates
