#include "trajectory/angle_unwrap.h"

#include <cmath>
#include <numbers>

namespace sixbar::trajectory {

void unwrap_angles(std::span<double> psi) {
  constexpr double two_pi = 2 * std::numbers::pi;
  for (std::size_t k = 1; k < psi.size(); ++k) {
    const double jump = psi[k] - psi[k - 1];
    psi[k] -= two_pi * std::round(jump / two_pi);
  }
}

}  // namespace sixbar::trajectory
