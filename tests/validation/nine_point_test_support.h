#pragma once
// Shared by the validation tests: random points and a real four-bar with its nine coupler points.
#include <cmath>
#include <complex>
#include <optional>
#include <random>
#include <vector>

#include "support/validation/fourbar_nine_point.h"

namespace sixbar::validation::testing {

inline Complex random_complex(std::mt19937_64& rng, double scale = 1.0) {
  std::normal_distribution<double> g;
  return {scale * g(rng), scale * g(rng)};
}

// A real four-bar (ground pivots A, B, moving pivots C, D, coupler point P rigid with C D) in nine
// assembled positions, written as a physical solution of the nine-point problem: the unknowns with
// barred = conjugate, the displacements of P from its first position, the coupler rotations.
struct PlantedFourBar {
  std::vector<Complex> x;           // 24 unknowns
  std::vector<Complex> parameters;  // 16
};

// Draws linkages until one assembles at nine crank angles spread over a turn (the crank need not turn
// fully: the angles are taken where the loop closes, always on the same assembly branch).
inline PlantedFourBar planted_four_bar(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    const Complex A(u(rng), u(rng)), B(1.5 + u(rng), u(rng));
    const double crank = 0.5 + 0.5 * (1 + u(rng)), rocker = 1.0 + (1 + u(rng)), coupler = 1.0 + (1 + u(rng));
    const Complex offset(0.3 + u(rng), 0.5 * u(rng));  // P relative to C in the coupler's frame (C -> D = +real)
    std::vector<Complex> P, theta;
    Complex C0, D0;
    for (int k = 0; k < 40 && P.size() < 9; ++k) {
      const double phi = 2 * M_PI * k / 40;
      const Complex C = A + std::polar(crank, phi);
      // D on both circles |D - C| = coupler, |D - B| = rocker: the branch to the left of C -> B.
      const Complex cb = B - C;
      const double d = std::abs(cb);
      const double along = (coupler * coupler - rocker * rocker + d * d) / (2 * d);
      const double h2 = coupler * coupler - along * along;
      if (h2 <= 0.01) continue;
      const Complex D = C + cb / d * Complex(along, std::sqrt(h2));
      const Complex dir = (D - C) / coupler;  // the coupler's orientation
      if (P.empty()) C0 = C, D0 = D;
      P.push_back(C + dir * offset);
      theta.push_back(dir);
    }
    if (P.size() < 9) continue;
    PlantedFourBar planted;
    planted.x.assign(kNinePointUnknowns, 0.0);
    planted.parameters.assign(kNinePointParameters, 0.0);
    const Complex x = C0 - P[0], a = A - P[0], y = D0 - P[0], b = B - P[0];
    const Complex dyads[4] = {x, a, y, b};
    for (int k = 0; k < 4; ++k) {
      planted.x[k] = dyads[k];
      planted.x[4 + k] = std::conj(dyads[k]);
    }
    for (int j = 1; j <= kNinePointPositions; ++j) {
      const Complex rotation = theta[j] / theta[0];
      planted.x[index_gamma(j)] = rotation - 1.0;
      planted.x[index_gammab(j)] = std::conj(rotation) - 1.0;
      planted.parameters[index_delta(j)] = P[j] - P[0];
      planted.parameters[index_deltab(j)] = std::conj(P[j] - P[0]);
    }
    return planted;
  }
}

}  // namespace sixbar::validation::testing
