#pragma once
// The order-6 symmetry group of the Stephenson II synthesis equations (DESIGN.md §2.4) as a
// homotopy::GroupAction, so that monodromy and parameter homotopies track one path per orbit.
#include "homotopy/group_action.h"

namespace sixbar::synthesis {

class StephensonGroup final : public homotopy::GroupAction {
 public:
  int order() const override { return 6; }
  int num_variables() const override { return 10; }
  // mechanism::orbit order: [x, kappa1 x, kappa2 x, sigma x, sigma kappa1 x, sigma kappa2 x]. False where
  // a cognate map divides by zero (H = G) or leaves the finite numbers.
  bool orbit(const homotopy::Complex* x, homotopy::Complex* out) const override;
};

}  // namespace sixbar::synthesis
