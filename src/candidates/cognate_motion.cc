#include "candidates/cognate_motion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mechanism/symmetry.h"

namespace sixbar::candidates {

using mechanism::Complex;
using mechanism::Linkage;

CognateMap::CognateMap(const Linkage& base, int element) : element_(element) {
  if (element < 0 || element > 5) throw std::invalid_argument("orbit element must be 0..5");
  lambda_ = (base.C - base.G) / (base.H - base.G);
}

Linkage CognateMap::operator()(const Linkage& m) const {
  Linkage out = m;
  const int kappa = element_ % 3;
  if (kappa == 1) {  // keeps D: F' = O, G' = D + C - G, H' = C - (1 - lambda)(G - D)
    out.F = m.D + lambda_ * (m.F - m.D);
    out.G = m.D + m.C - m.G;
    out.H = m.C - (1.0 - lambda_) * (m.G - m.D);
  } else if (kappa == 2) {  // keeps F: D' = O, G' = C - lambda (H - F), H' = F + C - H
    out.D = m.D + lambda_ * (m.F - m.D);
    out.G = m.C - lambda_ * (m.H - m.F);
    out.H = m.F + m.C - m.H;
  }
  if (element_ >= 3) {  // sigma: D <-> F, G <-> H
    std::swap(out.D, out.F);
    std::swap(out.G, out.H);
  }
  return out;
}

int orbit_element(const Linkage& base, const Linkage& member, double tolerance) {
  if (base.H == base.G) return -1;
  const mechanism::Orbit orbit = mechanism::orbit(base.unknowns());
  const mechanism::Unknowns x = member.unknowns();
  for (int g = 0; g < mechanism::kOrbitSize; ++g) {
    double worst = 0;
    for (std::size_t k = 0; k < 5; ++k)
      worst = std::max(worst, std::abs(x[k] - orbit[static_cast<std::size_t>(g)][k]) /
                                  (1 + std::abs(x[k]) + std::abs(orbit[static_cast<std::size_t>(g)][k])));
    if (worst <= tolerance) return g;
  }
  return -1;
}

}  // namespace sixbar::candidates
