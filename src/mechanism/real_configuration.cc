#include "mechanism/real_configuration.h"

#include <cmath>

namespace sixbar::mechanism {

namespace {

// The parts of the loop equations at (phi, psi): b = C_j - D_j, d = C_j - F_j and their psi-derivatives.
struct Loop {
  Complex a, c, f, g, b, d, b_psi, d_psi;
};

Loop loop_at(const Linkage& l, Complex Q, Complex S) {
  const Complex I(0, 1);
  Loop o;
  o.a = l.G - l.C;
  o.c = l.H - l.C;
  o.f = l.G - l.D;
  o.g = l.H - l.F;
  o.b = Q * l.C - 1.0 - S * (l.D - 1.0);  // paper eq. 39 with A = 0, B = 1
  o.d = Q * l.C - 1.0 - S * (l.F - 1.0);
  o.b_psi = -I * S * (l.D - 1.0);
  o.d_psi = -I * S * (l.F - 1.0);
  return o;
}

// The two unit-modulus roots of u R^2 - p R + conj(u) = 0 (|b + R a|^2 = |f|^2 with u = a conj(b)).
std::array<Complex, 2> dyad_roots(Complex a, Complex b, Complex f) {
  const Complex u = a * std::conj(b);
  const double p = std::norm(f) - std::norm(a) - std::norm(b);
  const Complex root = std::sqrt(Complex(p * p) - 4.0 * std::norm(u));
  return {(p + root) / (2.0 * u), (p - root) / (2.0 * u)};
}

}  // namespace

// e^{-i t} to third order: |w| = 1 - t^4 / 24 + ..., so renormalized only for steps above 1e-4 (below,
// the modulus is 1 to round-off); its angle is off by O(t^5), which Newton's next step absorbs.
Complex rotation_by_minus(double t) {
  const Complex w(1 - 0.5 * t * t, -t + t * t * t / 6);
  return std::abs(t) < 1e-4 ? w : w / std::sqrt(std::norm(w));
}

RealConfigurationResult refine_real_configuration(const Linkage& linkage, Complex Q, Complex S, Complex R,
                                                  int max_iterations) {
  // Constant over the iterations: u = (Q C - 1) - S (D - 1) + R a, v = (Q C - 1) - S (F - 1) + R c.
  const Complex a = linkage.G - linkage.C, c = linkage.H - linkage.C;
  const Complex D1 = linkage.D - 1.0, F1c = linkage.F - 1.0, QC1 = Q * linkage.C - 1.0;
  const double f2 = std::norm(linkage.G - linkage.D), g2 = std::norm(linkage.H - linkage.F);
  // Im(conj(x) y): with du/dpsi = -i S (D - 1) and du/dtheta = i R a, dF/dx = 2 Re(conj(u) du/dx) is
  // 2 Im(conj(u) S (D - 1)) and -2 Im(conj(u) R a).
  auto cross = [](Complex x, Complex y) { return x.real() * y.imag() - x.imag() * y.real(); };
  RealConfigurationResult out;
  for (int it = 0; it < max_iterations; ++it) {
    const Complex SD = S * D1, SF = S * F1c, Ra = R * a, Rc = R * c;
    const Complex u = QC1 - SD + Ra, v = QC1 - SF + Rc;
    const double nu = std::norm(u), nv = std::norm(v);
    const double F1 = nu - f2, F2 = nv - g2;
    const double J11 = 2 * cross(u, SD), J12 = -2 * cross(u, Ra);
    const double J21 = 2 * cross(v, SF), J22 = -2 * cross(v, Rc);
    const double det = J11 * J22 - J12 * J21;
    if (!(std::abs(det) > 0) || !std::isfinite(det)) return out;
    const double inverse = 1 / det;
    const double dpsi = (F1 * J22 - F2 * J12) * inverse, dtheta = (J11 * F2 - J21 * F1) * inverse;
    if (!std::isfinite(dpsi) || !std::isfinite(dtheta) || std::abs(dpsi) + std::abs(dtheta) > 1.0) return out;
    S *= rotation_by_minus(dpsi);
    R *= rotation_by_minus(dtheta);
    // Converged at round-off in the residuals (the last step may stay larger near a turning point, where
    // the Jacobian is nearly singular) or with a step whose square is below round-off.
    const double scale = f2 + g2 + nu + nv;
    const double step = std::abs(dpsi) + std::abs(dtheta), residual = std::abs(F1) + std::abs(F2);
    if (step <= 1e-9 || (residual <= 1e-13 * scale && step <= 1e-8)) {
      out.converged = true;
      break;
    }
  }
  out.S = S;
  out.R = R;
  return out;
}

std::array<Complex, 4> dyad_rotations(const Linkage& linkage, Complex Q, Complex S) {
  const Loop o = loop_at(linkage, Q, S);
  const auto r = dyad_roots(o.a, o.b, o.f), s = dyad_roots(o.c, o.d, o.g);
  return {r[0], r[1], s[0], s[1]};
}

Configuration real_configuration(const Linkage& linkage, Complex Q, Complex S, Complex R) {
  const Loop o = loop_at(linkage, Q, S);
  Configuration c;
  c.S = S;
  c.R = R;
  c.T = (o.b + c.R * o.a) / o.f;  // eq. 27
  c.U = (o.d + c.R * o.c) / o.g;  // eq. 28
  c.is_real = true;
  return c;
}

}  // namespace sixbar::mechanism
