#include "mechanism/position_analysis.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "mechanism/stephenson_equations.h"

namespace sixbar::mechanism {

namespace {

// E at output rotation S with Sb = 1/S (docs/equations.md §4).
EquationParts<Complex> parts_at(const Unknowns& x, Complex Q, Complex S) {
  return equation_parts(x.data(), Q, S, 1.0 / Q, 1.0 / S);
}

}  // namespace

int Sextic::degree() const {
  for (int n = 6; n >= 0; --n)
    if (c[n] != Complex(0.0)) return n;
  return -1;
}

Complex Sextic::operator()(Complex S) const {
  Complex v = c[6];
  for (int n = 5; n >= 0; --n) v = v * S + c[n];
  return v;
}

double Configuration::psi() const { return std::arg(S); }

int Positions::real_count() const {
  int n = 0;
  for (int k = 0; k < count; ++k) n += configurations[k].is_real ? 1 : 0;
  return n;
}

Sextic position_sextic(const Linkage& linkage, double phi) {
  const Unknowns x = linkage.unknowns();
  const Complex Q = std::polar(1.0, phi);
  constexpr int M = 8;
  std::array<Complex, M> samples;
  std::array<Complex, M> roots_of_unity;
  for (int k = 0; k < M; ++k) {
    roots_of_unity[k] = std::polar(1.0, 2 * std::numbers::pi * k / M);
    const Complex S = roots_of_unity[k];
    samples[k] = S * S * S * parts_at(x, Q, S).E;  // docs/equations.md §4: S^3 E(S)
  }
  Sextic p;
  for (int n = 0; n <= 6; ++n) {
    Complex sum = 0;
    for (int k = 0; k < M; ++k) sum += samples[k] * std::conj(roots_of_unity[(k * n) % M]);
    p.c[n] = sum / double(M);
  }
  return p;
}

Configuration configuration_at(const Linkage& linkage, double phi, Complex S, double real_tolerance) {
  const Unknowns x = linkage.unknowns();
  const Complex Q = std::polar(1.0, phi);
  const auto e = parts_at(x, Q, S);
  Configuration conf;
  conf.S = S;
  conf.R = e.N / e.Delta;            // eq. 38 solved by Cramer's rule (docs/equations.md §2)
  conf.T = (e.b + conf.R * e.a) / e.f;  // eq. 27
  conf.U = (e.d + conf.R * e.c) / e.g;  // eq. 28
  auto on_circle = [&](Complex z) { return std::abs(std::abs(z) - 1.0) <= real_tolerance; };
  // For a physical linkage |S| = 1 implies |R| = |T| = |U| = 1 (docs/equations.md §4), so S alone decides;
  // R, T, U lose accuracy where two configurations share psi (Delta -> 0) and would only add noise.
  auto finite = [](Complex z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); };
  conf.is_real = on_circle(conf.S) && finite(conf.R) && finite(conf.T) && finite(conf.U);
  return conf;
}

double loop_residual(const Linkage& l, double phi, const Configuration& k) {
  const Complex A = Linkage::A, B = Linkage::B, Q = std::polar(1.0, phi);
  const Complex loop1 = A - B + Q * (l.C - A) + k.R * (l.G - l.C) - k.S * (l.D - B) - k.T * (l.G - l.D);
  const Complex loop2 = A - B + Q * (l.C - A) + k.R * (l.H - l.C) - k.S * (l.F - B) - k.U * (l.H - l.F);
  return std::max(std::abs(loop1), std::abs(loop2));  // paper eq. 27-28
}

int sextic_roots(const Sextic& p, std::array<Complex, 6>& roots, const PositionOptions& options) {
  double largest = 0;
  for (const Complex& c : p.c) largest = std::max(largest, std::abs(c));
  if (!(largest > 0) || !std::isfinite(largest)) return 0;
  int degree = 6;
  while (degree > 0 && std::abs(p.c[degree]) <= options.leading_tolerance * largest) --degree;
  int low = 0;  // roots at S = 0 are not configurations
  while (low < degree && std::abs(p.c[low]) <= options.leading_tolerance * largest) ++low;
  const int n = degree - low;
  if (n <= 0) return 0;

  Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> companion(n, n);
  companion.setZero();
  for (int r = 1; r < n; ++r) companion(r, r - 1) = 1.0;
  for (int r = 0; r < n; ++r) companion(r, n - 1) = -p.c[low + r] / p.c[degree];
  Eigen::ComplexEigenSolver<decltype(companion)> solver(companion, false);
  const auto& eigenvalues = solver.eigenvalues();
  for (int r = 0; r < n; ++r) {
    Complex S = eigenvalues[r];
    // Two Newton steps on the sextic itself.
    for (int it = 0; it < 2; ++it) {
      Complex v = p.c[6], dv = 0;
      for (int m = 5; m >= 0; --m) {
        dv = dv * S + v;
        v = v * S + p.c[m];
      }
      if (dv != Complex(0.0)) S -= v / dv;
    }
    roots[r] = S;
  }
  return n;
}

Positions solve_positions(const Linkage& linkage, double phi, const PositionOptions& options) {
  const Sextic p = position_sextic(linkage, phi);
  Positions out;
  std::array<Complex, 6> roots{};
  const int n = sextic_roots(p, roots, options);
  if (n <= 0) return out;
  std::array<Configuration, 6> found{};
  for (int r = 0; r < n; ++r) {
    Complex S = roots[r];
    if (std::abs(std::abs(S) - 1.0) <= options.real_tolerance) {
      // On the unit circle S^-3 P(S) = E(psi) is real (docs/equations.md §4): Newton on psi keeps S on the circle.
      double psi = std::arg(S);
      for (int it = 0; it < 3; ++it) {
        const Complex Z = std::polar(1.0, psi);
        Complex v = p.c[6], dv = 0;
        for (int m = 5; m >= 0; --m) {
          dv = dv * Z + v;
          v = v * Z + p.c[m];
        }
        const Complex Z3 = Z * Z * Z;
        const Complex e = v / Z3;                                    // E(psi)
        const Complex de = Complex(0, 1) * (dv / (Z * Z) - 3.0 * v / Z3);  // dE/dpsi
        if (!(std::abs(de) > 0)) break;
        const double step = std::real(e / de);
        if (!(std::abs(step) < 1e-3)) break;  // near a double root: keep the projection
        psi -= step;
      }
      S = std::polar(1.0, psi);
    }
    found[r] = configuration_at(linkage, phi, S, options.real_tolerance);
  }
  // Insertion sort (n <= 6): real configurations first, each group by psi.
  auto before = [](const Configuration& u, const Configuration& v) {
    if (u.is_real != v.is_real) return u.is_real;
    return u.psi() < v.psi();
  };
  for (std::size_t r = 1; r < found.size() && r < std::size_t(n); ++r)
    for (std::size_t k = r; k > 0 && before(found[k], found[k - 1]); --k) std::swap(found[k], found[k - 1]);
  out.count = n;
  out.configurations = found;
  return out;
}

}  // namespace sixbar::mechanism
