#include "mechanism/symmetry.h"

#include <cmath>

#include "mechanism/stephenson_equations.h"

namespace sixbar::mechanism {

namespace {

struct Half {
  Complex C, D, F, G, H;
};

Half half(const Unknowns& x, int offset) {
  return {x[offset], x[offset + 1], x[offset + 2], x[offset + 3], x[offset + 4]};
}

Unknowns join(const Half& u, const Half& b) {
  return {u.C, u.D, u.F, u.G, u.H, b.C, b.D, b.F, b.G, b.H};
}

// docs/equations.md §3, applied to one half with its own lambda.
Half kappa1_half(const Half& h) {
  const Complex lambda = (h.C - h.G) / (h.H - h.G);
  const Complex O = h.D + lambda * (h.F - h.D);
  return {h.C, h.D, O, h.D + h.C - h.G, h.C - (1.0 - lambda) * (h.G - h.D)};
}

Half kappa2_half(const Half& h) {
  const Complex lambda = (h.C - h.G) / (h.H - h.G);
  const Complex O = h.D + lambda * (h.F - h.D);
  return {h.C, O, h.F, h.C - lambda * (h.H - h.F), h.F + h.C - h.H};
}

}  // namespace

Unknowns sigma(const Unknowns& x) {
  return {x[kC], x[kF], x[kD], x[kH], x[kG], x[kCb], x[kFb], x[kDb], x[kHb], x[kGb]};
}

Unknowns kappa1(const Unknowns& x) { return join(kappa1_half(half(x, 0)), kappa1_half(half(x, 5))); }

Unknowns kappa2(const Unknowns& x) { return join(kappa2_half(half(x, 0)), kappa2_half(half(x, 5))); }

Orbit orbit(const Unknowns& x) {
  const Unknowns k1 = kappa1(x), k2 = kappa2(x);
  return {x, k1, k2, sigma(x), sigma(k1), sigma(k2)};
}

bool canonical_less(const Unknowns& a, const Unknowns& b, double tolerance) {
  for (int k = 0; k < kNumUnknowns; ++k) {
    const double scale = tolerance * (1 + std::abs(a[k]) + std::abs(b[k]));
    const double parts_a[2] = {a[k].real(), a[k].imag()};
    const double parts_b[2] = {b[k].real(), b[k].imag()};
    for (int r = 0; r < 2; ++r) {
      if (parts_a[r] < parts_b[r] - scale) return true;
      if (parts_b[r] < parts_a[r] - scale) return false;
    }
  }
  return false;
}

int canonical_index(const Orbit& members, double tolerance) {
  int best = 0;
  for (int m = 1; m < kOrbitSize; ++m)
    if (canonical_less(members[m], members[best], tolerance)) best = m;
  return best;
}

Unknowns canonical(const Unknowns& x, double tolerance) {
  const Orbit members = orbit(x);
  return members[canonical_index(members, tolerance)];
}

std::array<Linkage, 3> cognates(const Linkage& linkage) {
  const Unknowns x = linkage.unknowns();
  return {linkage, linkage_from_unknowns(kappa1(x)), linkage_from_unknowns(kappa2(x))};
}

bool StephensonGroupAction::orbit(const homotopy::Complex* x, homotopy::Complex* out) const {
  Unknowns u;
  for (int k = 0; k < kNumUnknowns; ++k) u[k] = out[k] = x[k];
  if (u[kH] == u[kG] || u[kHb] == u[kGb]) return false;
  const Orbit members = mechanism::orbit(u);
  for (int m = 1; m < kOrbitSize; ++m)
    for (int k = 0; k < kNumUnknowns; ++k) out[kNumUnknowns * m + k] = members[m][k];
  return true;
}

}  // namespace sixbar::mechanism
