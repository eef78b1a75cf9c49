#include "support/validation/fourbar_cognates.h"

#include <algorithm>
#include <cmath>

namespace sixbar::validation {

namespace {

// A denominator this small against the size of its terms makes a map undefined.
bool usable(Complex denominator, Complex u, Complex w) {
  return std::abs(denominator) > 1e-12 * (std::abs(u) + std::abs(w)) && std::isfinite(std::abs(denominator));
}

// rho on one half (x, a, y, b) of the dyad unknowns, written to out[0..4).
bool cognate_half(Complex x, Complex a, Complex y, Complex b, Complex* out) {
  const Complex den = x - y;
  if (!usable(den, x, y)) return false;
  out[0] = y * (x - a) / den;
  out[1] = (b * x - a * y) / den;
  out[2] = a - x;
  out[3] = a;
  return true;
}

// rho on the 24 unknowns at parameters p: the dyads by the formula, the rotations from the old crank.
bool cognate_24(const Complex* in, const Complex* p, Complex* out) {
  if (!roberts_cognate(in, out)) return false;
  const Complex crank = in[kX] - in[kA], crankb = in[kXb] - in[kAb];
  if (!usable(crank, in[kX], in[kA]) || !usable(crankb, in[kXb], in[kAb])) return false;
  for (int j = 1; j <= kNinePointPositions; ++j) {
    out[index_gamma(j)] = (p[index_delta(j)] + in[index_gamma(j)] * in[kX]) / crank;
    out[index_gammab(j)] = (p[index_deltab(j)] + in[index_gammab(j)] * in[kXb]) / crankb;
  }
  return true;
}

}  // namespace

void swap_dyads(const Complex* x, Complex* out) {
  const Complex s[kDyadUnknowns] = {x[kY], x[kB], x[kX], x[kA], x[kYb], x[kBb], x[kXb], x[kAb]};
  std::copy(s, s + kDyadUnknowns, out);
}

bool roberts_cognate(const Complex* x, Complex* out) {
  Complex half[4], halfb[4];
  if (!cognate_half(x[kX], x[kA], x[kY], x[kB], half) || !cognate_half(x[kXb], x[kAb], x[kYb], x[kBb], halfb))
    return false;
  std::copy(half, half + 4, out);
  std::copy(halfb, halfb + 4, out + 4);
  return true;
}

bool nine_point_orbit(const Complex* x, const Complex* p, Complex* out) {
  constexpr int n = kNinePointUnknowns;
  std::copy(x, x + n, out);
  if (!cognate_24(out, p, out + n) || !cognate_24(out + n, p, out + 2 * n)) return false;
  for (int k = 0; k < 3; ++k) {
    const Complex* member = out + k * n;
    Complex* swapped = out + (3 + k) * n;
    swap_dyads(member, swapped);
    std::copy(member + kDyadUnknowns, member + n, swapped + kDyadUnknowns);
  }
  return true;
}

bool CognateGroupAction::orbit(const Complex* x, Complex* out) const {
  constexpr int n = kDyadUnknowns;
  std::copy(x, x + n, out);
  if (!roberts_cognate(out, out + n) || !roberts_cognate(out + n, out + 2 * n)) return false;
  for (int k = 0; k < 3; ++k) swap_dyads(out + k * n, out + (3 + k) * n);
  return true;
}

bool DyadSwapAction::orbit(const Complex* x, Complex* out) const {
  constexpr int n = kNinePointUnknowns;
  std::copy(x, x + n, out);
  swap_dyads(x, out + n);
  std::copy(x + kDyadUnknowns, x + n, out + n + kDyadUnknowns);
  return true;
}

}  // namespace sixbar::validation
