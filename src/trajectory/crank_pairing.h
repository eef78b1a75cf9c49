#pragma once
// The crank angles phi_k paired with the joint-angle samples (paper eq. 22-23), and the sampling
// conventions of the Fourier fit that go with them.
#include <vector>

namespace sixbar::trajectory {

enum class FourierConvention {
  // Paper eq. 22 and 25 as printed: phi_k = 2 pi (k - 1) / (n - 1), so phi_1 = 0 and phi_n = 2 pi carry
  // two different samples, and a_m, b_m = (2 / (n - 1)) sum_{k=1..n}. Reproduces Table 2's psi_A..psi_C.
  kLiteral,
  // Samples equally spaced on [0, 2 pi): phi_k = 2 pi (k - 1) / n and a_m, b_m = (2 / n) sum, the exact
  // discrete Fourier transform. Reproduces Table 2's psi_D from Table 3 (docs/equations.md §1).
  kPeriodic,
};

// phi_k, k = 1..n (stored 0-based), for the convention: eq. 22 for kLiteral.
std::vector<double> crank_angles(int n, FourierConvention convention);

}  // namespace sixbar::trajectory
