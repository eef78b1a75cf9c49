#pragma once
// Making a sampled angle continuous: each sample is shifted by a multiple of 2 pi so that it differs from
// its predecessor by at most pi. Joint angles from atan2 jump by 2 pi where they cross +-pi; the Fourier
// fit needs the continuous function.
#include <span>

namespace sixbar::trajectory {

void unwrap_angles(std::span<double> psi);

}  // namespace sixbar::trajectory
