#pragma once
// Four double-double numbers in lock-step (homotopy::DD, vectorized): high and low parts as vectors of four
// doubles, the same error-free transformations lane by lane. Complex double-double lanes on top let the
// templated equation code evaluate four equations in double-double at about the cost of one, as
// ComplexLanes does in double (homotopy/complex_lanes.h).
#include "homotopy/complex_lanes.h"
#include "homotopy/double_double.h"

#if defined(__FMA__)
#include <immintrin.h>
#endif

namespace sixbar::homotopy {

struct DDLanes {
  using Vector = LaneVector<4>::type;
  Vector hi, lo;

  DDLanes() : hi(Vector{}), lo(Vector{}) {}
  explicit DDLanes(double x) : hi(Vector{} + x), lo(Vector{}) {}
  DDLanes(Vector h, Vector l) : hi(h), lo(l) {}

  DD lane(int k) const { return {hi[k], lo[k]}; }
};

namespace dd_lanes_detail {
using Vector = DDLanes::Vector;
inline DDLanes two_sum(Vector a, Vector b) {
  const Vector s = a + b;
  const Vector bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
inline DDLanes quick_two_sum(Vector a, Vector b) {
  const Vector s = a + b;
  return {s, b - (s - a)};
}
// a b - p exactly, p = fl(a b).
inline Vector product_error(Vector a, Vector b, Vector p) {
#if defined(__FMA__)
  return _mm256_fmsub_pd(a, b, p);
#else
  Vector e;
  for (int k = 0; k < 4; ++k) e[k] = std::fma(a[k], b[k], -p[k]);
  return e;
#endif
}
}  // namespace dd_lanes_detail

inline DDLanes operator-(const DDLanes& a) { return {-a.hi, -a.lo}; }

inline DDLanes operator+(const DDLanes& a, const DDLanes& b) {
  using namespace dd_lanes_detail;
  DDLanes s = two_sum(a.hi, b.hi);
  const DDLanes t = two_sum(a.lo, b.lo);
  s.lo += t.hi;
  s = quick_two_sum(s.hi, s.lo);
  s.lo += t.lo;
  return quick_two_sum(s.hi, s.lo);
}
inline DDLanes operator-(const DDLanes& a, const DDLanes& b) { return a + (-b); }

inline DDLanes operator*(const DDLanes& a, const DDLanes& b) {
  using namespace dd_lanes_detail;
  const Vector p = a.hi * b.hi;
  Vector lo = product_error(a.hi, b.hi, p);
  lo += a.hi * b.lo + a.lo * b.hi;
  return quick_two_sum(p, lo);
}

// The algorithm of homotopy::DD's division, lane by lane.
inline DDLanes operator/(const DDLanes& a, const DDLanes& b) {
  using namespace dd_lanes_detail;
  const Vector zero{};
  const Vector q1 = a.hi / b.hi;
  DDLanes r = a - DDLanes(q1, zero) * b;
  const Vector q2 = r.hi / b.hi;
  r = r - DDLanes(q2, zero) * b;
  const Vector q3 = r.hi / b.hi;
  return quick_two_sum(q1, q2) + DDLanes(q3, zero);
}

struct ComplexDDLanes {
  static constexpr int kWidth = 4;
  DDLanes re, im;

  ComplexDDLanes() : re(), im() {}
  explicit ComplexDDLanes(double r) : re(r), im() {}
  ComplexDDLanes(const DDLanes& r, const DDLanes& i) : re(r), im(i) {}

  ComplexDD lane(int k) const { return {re.lane(k), im.lane(k)}; }

  friend ComplexDDLanes operator+(const ComplexDDLanes& a, const ComplexDDLanes& b) {
    return {a.re + b.re, a.im + b.im};
  }
  friend ComplexDDLanes operator-(const ComplexDDLanes& a, const ComplexDDLanes& b) {
    return {a.re - b.re, a.im - b.im};
  }
  friend ComplexDDLanes operator-(const ComplexDDLanes& a) { return {-a.re, -a.im}; }
  friend ComplexDDLanes operator*(const ComplexDDLanes& a, const ComplexDDLanes& b) {
    return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
  }
  ComplexDDLanes& operator+=(const ComplexDDLanes& b) { return *this = *this + b; }
};

// Lanes from four complex double-double numbers.
inline ComplexDDLanes make_lanes(const ComplexDD& a, const ComplexDD& b, const ComplexDD& c, const ComplexDD& d) {
  using V = DDLanes::Vector;
  return {DDLanes(V{a.re.hi, b.re.hi, c.re.hi, d.re.hi}, V{a.re.lo, b.re.lo, c.re.lo, d.re.lo}),
          DDLanes(V{a.im.hi, b.im.hi, c.im.hi, d.im.hi}, V{a.im.lo, b.im.lo, c.im.lo, d.im.lo})};
}

// 1 / z as ComplexDD's division computes it: conj(z) / |z|^2.
inline ComplexDDLanes reciprocal(const ComplexDDLanes& z) {
  const DDLanes d = z.re * z.re + z.im * z.im;
  return {z.re / d, (-z.im) / d};
}

}  // namespace sixbar::homotopy
