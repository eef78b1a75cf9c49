#include "mechanism/linkage.h"

#include <algorithm>
#include <cmath>

namespace sixbar::mechanism {

Unknowns Linkage::unknowns() const {
  return {C, D, F, G, H, std::conj(C), std::conj(D), std::conj(F), std::conj(G), std::conj(H)};
}

bool is_physical(const Unknowns& x, double tolerance) {
  for (int k = 0; k < 5; ++k) {
    if (!(std::abs(x[k + 5] - std::conj(x[k])) <= tolerance * (1 + std::abs(x[k])))) return false;
  }
  return true;
}

Linkage linkage_from_unknowns(const Unknowns& x) {
  auto mean = [&](int k) { return 0.5 * (x[k] + std::conj(x[k + 5])); };
  return {mean(0), mean(1), mean(2), mean(3), mean(4)};
}

Linkage normalize(const PlacedLinkage& placed, Placement* placement) {
  Placement map{placed.A, placed.B};
  if (placement) *placement = map;
  return {map.normalize(placed.C), map.normalize(placed.D), map.normalize(placed.F), map.normalize(placed.G),
          map.normalize(placed.H)};
}

PlacedLinkage place(const Linkage& l, const Placement& map) {
  return {map.A, map.B, map.place(l.C), map.place(l.D), map.place(l.F), map.place(l.G), map.place(l.H)};
}

std::array<double, 10> LinkLengths::all() const {
  return {ground_AB, crank_AC, output_BD, output_BF, output_DF, coupler_CG, coupler_CH, coupler_GH, dyad_DG,
          dyad_FH};
}

double LinkLengths::ratio() const {
  auto v = all();
  auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi / *lo;
}

LinkLengths link_lengths(const Linkage& l) {
  const Complex A = Linkage::A, B = Linkage::B;
  LinkLengths s;
  s.ground_AB = std::abs(B - A);
  s.crank_AC = std::abs(l.C - A);
  s.output_BD = std::abs(l.D - B);
  s.output_BF = std::abs(l.F - B);
  s.output_DF = std::abs(l.F - l.D);
  s.coupler_CG = std::abs(l.G - l.C);
  s.coupler_CH = std::abs(l.H - l.C);
  s.coupler_GH = std::abs(l.H - l.G);
  s.dyad_DG = std::abs(l.G - l.D);
  s.dyad_FH = std::abs(l.H - l.F);
  return s;
}

namespace {
// Height of the triangle (p, q, r) over its longest side, relative to that side.
double relative_height(Complex p, Complex q, Complex r) {
  double longest = std::max({std::abs(q - p), std::abs(r - q), std::abs(p - r)});
  double twice_area = std::abs(std::imag(std::conj(q - p) * (r - p)));
  return twice_area / (longest * longest);
}
}  // namespace

std::string degeneracy(const Linkage& l, double tolerance) {
  const Unknowns x = l.unknowns();
  for (int k = 0; k < 5; ++k) {
    if (!std::isfinite(x[k].real()) || !std::isfinite(x[k].imag()))
      return std::string("joint ") + "CDFGH"[k] + " is not a finite point";
  }
  const LinkLengths s = link_lengths(l);
  struct Named {
    double length;
    const char* what;
  };
  const Named links[] = {{s.crank_AC, "crank AC has zero length (C coincides with A)"},
                         {s.output_BD, "link BDF has a zero-length side BD (D coincides with B)"},
                         {s.output_BF, "link BDF has a zero-length side BF (F coincides with B)"},
                         {s.output_DF, "link BDF has a zero-length side DF (D coincides with F)"},
                         {s.coupler_CG, "link CGH has a zero-length side CG (G coincides with C)"},
                         {s.coupler_CH, "link CGH has a zero-length side CH (H coincides with C)"},
                         {s.coupler_GH, "link CGH has a zero-length side GH (G coincides with H)"},
                         {s.dyad_DG, "link DG has zero length (G coincides with D)"},
                         {s.dyad_FH, "link FH has zero length (H coincides with F)"}};
  for (const auto& link : links)
    if (!(link.length > tolerance)) return link.what;
  if (!(relative_height(Linkage::B, l.D, l.F) > tolerance)) return "link BDF is collinear (B, D, F on one line)";
  if (!(relative_height(l.C, l.G, l.H) > tolerance)) return "link CGH is collinear (C, G, H on one line)";
  return {};
}

Linkage moved(const Linkage& l, Complex Q, Complex R, Complex S) {
  const Complex B = Linkage::B;
  const Complex Cj = Q * l.C;
  return {Cj, B + S * (l.D - B), B + S * (l.F - B), Cj + R * (l.G - l.C), Cj + R * (l.H - l.C)};
}

}  // namespace sixbar::mechanism
