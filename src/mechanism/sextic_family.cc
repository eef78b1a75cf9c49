#include "mechanism/sextic_family.h"

#include <cmath>
#include <numbers>

#include "mechanism/stephenson_equations.h"

namespace sixbar::mechanism {

SexticFamily::SexticFamily(const Linkage& linkage) {
  constexpr int M = 8;
  const Unknowns x = linkage.unknowns();
  std::array<Complex, M> w;
  for (int k = 0; k < M; ++k) w[k] = std::polar(1.0, 2 * std::numbers::pi * k / M);
  // c[l][n]: coefficient n of the sextic at Q = w^l (the inverse DFT in S, as position_sextic does).
  std::array<std::array<Complex, 7>, M> c{};
  for (int l = 0; l < M; ++l) {
    std::array<Complex, M> samples;
    for (int k = 0; k < M; ++k) {
      const Complex S = w[k];
      samples[k] = S * S * S * equation_parts(x.data(), w[l], S, std::conj(w[l]), std::conj(S)).E;
    }
    for (int n = 0; n <= 6; ++n) {
      Complex sum = 0;
      for (int k = 0; k < M; ++k) sum += samples[k] * std::conj(w[(k * n) % M]);
      c[l][n] = sum / double(M);
    }
  }
  // The inverse DFT in Q: m = -3..3 are distinct modulo 8 (m = 4 would be the 8th, and is zero).
  for (int n = 0; n <= 6; ++n)
    for (int m = -3; m <= 3; ++m) {
      Complex sum = 0;
      for (int l = 0; l < M; ++l) sum += c[l][n] * std::conj(w[((l * m) % M + M) % M]);
      a_[n][m + 3] = sum / double(M);
    }
}

Sextic SexticFamily::at(double phi) const { return at(std::polar(1.0, phi)); }

Sextic SexticFamily::at(Complex Q) const {
  std::array<Complex, 7> power;  // Q^m for m = -3..3, Q^-m = conj(Q^m) on the unit circle
  power[3] = 1.0;
  power[4] = Q;
  power[5] = Q * Q;
  power[6] = power[5] * Q;
  for (int m = 1; m <= 3; ++m) power[3 - m] = std::conj(power[3 + m]);
  Sextic p;
  for (int n = 0; n <= 6; ++n) {
    Complex sum = 0;
    for (int m = 0; m < 7; ++m) sum += a_[n][m] * power[m];
    p.c[n] = sum;
  }
  return p;
}

bool aberth_roots(const Sextic& p, std::array<Complex, 6>& z, int max_iterations, double tolerance) {
  double previous = 1e300;
  for (int it = 0; it < max_iterations; ++it) {
    // Jacobi form: the 15 reciprocals 1 / (z_i - z_k) serve both i and k.
    std::array<Complex, 6> s{};
    std::array<double, 6> nearest;  // squared distance to the nearest other root
    nearest.fill(1e300);
    for (int i = 0; i < 6; ++i)
      for (int k = i + 1; k < 6; ++k) {
        const Complex d = z[i] - z[k];
        const Complex t = 1.0 / d;
        s[i] += t;
        s[k] -= t;
        nearest[i] = std::min(nearest[i], std::norm(d));
        nearest[k] = std::min(nearest[k], std::norm(d));
      }
    double worst = 0;
    bool done = true;
    for (int i = 0; i < 6; ++i) {
      Complex v = p.c[6], dv = 0;
      for (int m = 5; m >= 0; --m) {
        dv = dv * z[i] + v;
        v = v * z[i] + p.c[m];
      }
      if (dv == Complex(0.0)) return false;
      const Complex w = v / dv;  // the Newton correction
      const Complex step = w / (1.0 - w * s[i]);
      if (!std::isfinite(step.real()) || !std::isfinite(step.imag())) return false;
      z[i] -= step;
      // The error left by this correction is about |w|^2 / (distance to the nearest root): squared, so
      // compared with tolerance^2 times that distance (no hypot, no sqrt).
      const double scale = 1 + std::norm(z[i]);
      worst = std::max(worst, std::norm(w) / scale);
      done = done && std::norm(w) * std::norm(w) <= tolerance * tolerance * std::min(nearest[i], scale) * scale;
    }
    if (done) return true;
    // A near-double root is only determined to about eps / separation: stop where the corrections stall.
    if (it >= 2 && worst < 1e-14 && worst > 0.0625 * previous) return true;
    previous = worst;
  }
  return false;
}

}  // namespace sixbar::mechanism
