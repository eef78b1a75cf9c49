#pragma once
// The transmission angles of one configuration of a Stephenson II linkage: at G between G->C and G->D, at
// H between H->C and H->F, in [0, pi] (docs/mechanism.md). 90 degrees is ideal; 0 or 180 is a locked dyad.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "mechanism/linkage.h"
#include "mechanism/position_analysis.h"

namespace sixbar::mechanism {

struct TransmissionAngle {
  double G = 0, H = 0;
  // The one farther from pi/2, as min(mu, pi - mu): 0 is a locked dyad.
  double worst() const { return std::min({G, std::numbers::pi - G, H, std::numbers::pi - H}); }
};

// Inline: its callers (the device's checks, the candidates' refinement) had it compiled with their own
// arithmetic, and a copy in another unit rounds differently.
inline TransmissionAngle transmission_angle(const Linkage& linkage, double phi, const Configuration& c) {
  const Linkage m = moved(linkage, std::polar(1.0, phi), c.R, c.S);  // paper eq. 27-28
  return {std::abs(std::arg((m.D - m.G) / (m.C - m.G))), std::abs(std::arg((m.F - m.H) / (m.C - m.H)))};
}

}  // namespace sixbar::mechanism
