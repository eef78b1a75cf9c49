#include "synthesis/stephenson_group.h"

#include <algorithm>
#include <cmath>

#include "mechanism/symmetry.h"

namespace sixbar::synthesis {

bool StephensonGroup::orbit(const homotopy::Complex* x, homotopy::Complex* out) const {
  mechanism::Unknowns u;
  std::copy(x, x + 10, u.begin());
  std::copy(u.begin(), u.end(), out);
  if (u[4] == u[3] || u[9] == u[8]) return false;  // lambda needs H != G (and Hb != Gb)
  mechanism::Orbit members = mechanism::orbit(u);
  for (int k = 0; k < 6; ++k) {
    for (const auto& v : members[static_cast<std::size_t>(k)])
      if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) return false;
    std::copy(members[static_cast<std::size_t>(k)].begin(), members[static_cast<std::size_t>(k)].end(), out + 10 * k);
  }
  return true;
}

}  // namespace sixbar::synthesis
