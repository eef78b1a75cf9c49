#include "mechanism/task_interpolant.h"

#include <array>
#include <cmath>
#include <complex>
#include <numbers>

#include "mechanism/crank_turn.h"

namespace sixbar::mechanism {

TargetFunction trigonometric_target(const TaskPositions& tasks) {
  constexpr int N = kTaskPositions, M = (N - 1) / 2;
  constexpr double kTwoPi = 2 * std::numbers::pi;
  // Net output turns over one crank turn, from the wrapped steps between consecutive positions.
  double total = 0;
  for (int j = 0; j < N; ++j) total += wrap_angle(tasks.psi[(j + 1) % N] - tasks.psi[j]);
  const double n = std::round(total / kTwoPi);
  std::array<double, N> g;  // psi_j - n phi_j, unwrapped along j
  g[0] = tasks.psi[0];
  for (int j = 1; j < N; ++j) g[j] = g[j - 1] + wrap_angle(tasks.psi[j] - tasks.psi[j - 1] - n * kTwoPi / N);
  std::array<double, M + 1> a{}, b{};
  for (int m = 0; m <= M; ++m)
    for (int j = 0; j < N; ++j) {
      a[m] += 2.0 / N * g[j] * std::cos(m * kTwoPi * j / N);
      b[m] += 2.0 / N * g[j] * std::sin(m * kTwoPi * j / N);
    }
  a[0] /= 2;
  TargetFunction target;
  target.f = [a, b, n](double phi) {
    // cos m phi + i sin m phi = e^{i phi}^m: one sine and cosine, then products.
    const std::complex<double> z = std::polar(1.0, phi);
    std::complex<double> zm = z;
    double v = a[0] + n * phi;
    for (int m = 1; m <= M; ++m, zm *= z) v += a[m] * zm.real() + b[m] * zm.imag();
    return v;
  };
  return target;
}

}  // namespace sixbar::mechanism
