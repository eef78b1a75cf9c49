#pragma once
// Shared helpers of the mechanism tests: seeded random linkages, generic complex solutions planted by
// solving each equation for its last parameter, and planted physical tasks.
#include <array>
#include <cmath>
#include <complex>
#include <random>

#include "support/planting.h"
#include "mechanism/stephenson_equations.h"
#include "mechanism/synthesis_system.h"

namespace sixbar::mechanism::testing {

inline Complex random_complex(std::mt19937_64& rng, double scale = 1.0) {
  std::normal_distribution<double> g(0.0, scale);
  return {g(rng), g(rng)};
}

// The roots of a cubic c0 + c1 z + c2 z^2 + c3 z^3 by Durand-Kerner iteration.
inline std::array<Complex, 3> cubic_roots(const std::array<Complex, 4>& c) {
  std::array<Complex, 3> z = {Complex(0.4, 0.9), Complex(-0.7, 0.3), Complex(0.2, -1.1)};
  auto p = [&](Complex x) { return ((c[3] * x + c[2]) * x + c[1]) * x + c[0]; };
  for (int it = 0; it < 500; ++it)
    for (int i = 0; i < 3; ++i) {
      Complex d = c[3];
      for (int k = 0; k < 3; ++k)
        if (k != i) d *= z[i] - z[k];
      z[i] -= p(z[i]) / d;
    }
  return z;
}

// A generic complex solution: x random in C^10, Q_j, S_j, Qb_j random near the unit circle, and Sb_j a
// root of E_j, which is a cubic in Sb_j (found by sampling it at the 4th roots of unity).
struct GenericSolution {
  Unknowns x;
  Parameters p;
};

inline GenericSolution generic_solution(std::mt19937_64& rng) {
  GenericSolution s;
  for (auto& v : s.x) v = random_complex(rng);
  for (int j = 1; j <= kPositions; ++j) {
    s.p[index_Q(j)] = std::polar(1.0, 3.0 * std::real(random_complex(rng))) + random_complex(rng, 0.2);
    s.p[index_S(j)] = std::polar(1.0, 3.0 * std::real(random_complex(rng))) + random_complex(rng, 0.2);
    s.p[index_Qb(j)] = 1.0 / s.p[index_Q(j)] + random_complex(rng, 0.2);
    std::array<Complex, 4> values, coefficients{};
    const Complex w[4] = {1.0, Complex(0, 1), -1.0, Complex(0, -1)};
    for (int k = 0; k < 4; ++k)
      values[k] = equation_parts(s.x.data(), s.p[index_Q(j)], s.p[index_S(j)], s.p[index_Qb(j)], w[k]).E;
    for (int n = 0; n < 4; ++n) {
      for (int k = 0; k < 4; ++k) coefficients[n] += values[k] * std::conj(w[(k * n) % 4]);
      coefficients[n] /= 4.0;
    }
    s.p[index_Sb(j)] = cubic_roots(coefficients)[0];
  }
  return s;
}

}  // namespace sixbar::mechanism::testing
