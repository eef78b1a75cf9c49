#pragma once
// A finite group acting freely on the solutions of a parameterized system and commuting with every
// parameter homotopy of it (the maps do not depend on the parameters). Monodromy and parameter
// homotopies then track one representative per orbit and expand the orbits at the end.
#include "homotopy/system.h"

namespace sixbar::homotopy {

class GroupAction {
 public:
  virtual ~GroupAction() = default;
  virtual int order() const = 0;
  virtual int num_variables() const = 0;
  // Writes the orbit of x, order() points of num_variables() entries each, x itself first.
  // Returns false where a map is undefined at x (a degenerate point): then only out[0..n) is valid.
  virtual bool orbit(const Complex* x, Complex* out) const = 0;
};

}  // namespace sixbar::homotopy
