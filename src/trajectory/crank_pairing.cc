#include "trajectory/crank_pairing.h"

#include <numbers>

namespace sixbar::trajectory {

std::vector<double> crank_angles(int n, FourierConvention convention) {
  std::vector<double> phi;
  if (n <= 0) return phi;
  phi.reserve(static_cast<std::size_t>(n));
  const int divisions = convention == FourierConvention::kLiteral ? n - 1 : n;  // paper eq. 22 for kLiteral
  for (int k = 0; k < n; ++k)
    phi.push_back(divisions > 0 ? 2 * std::numbers::pi * k / divisions : 0.0);
  return phi;
}

}  // namespace sixbar::trajectory
