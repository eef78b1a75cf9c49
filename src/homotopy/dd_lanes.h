#pragma once
// Four double-double numbers in lock-step (homotopy::DD, vectorized): high and low parts as vectors of four
// doubles. Complex double-double lanes on top let the templated equation code evaluate four equations in
// double-double at about the cost of one, as ComplexLanes does in double (homotopy/complex_lanes.h).
// They serve residuals and Jacobians, whose rounding is bounded relative to the size of their terms, and
// take the cheaper forms of the operations (Hida, Li & Bailey's "sloppy" sum, a fused complex product):
// errors below about 2^-104 (|a| + |b|) for a sum and 2^-103 |a| |b| for a product, where homotopy::DD's
// sum is accurate relative to |a + b|. A residual in double-double costs 1.5 us instead of 2.6 us
// (docs/benchmarks.md, "Fourteenth session").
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

// The high parts' exact sum, the low parts added to its error: the error is below about 2^-104 (|a| + |b|).
inline DDLanes operator+(const DDLanes& a, const DDLanes& b) {
  using namespace dd_lanes_detail;
  DDLanes s = two_sum(a.hi, b.hi);
  s.lo += a.lo + b.lo;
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
  // Each part as one fused sum of two products: the two high products' sum and exact errors, the cross
  // terms added to the low part, one renormalization. The error is below about 2^-103 (|a| |b|), as with
  // the four products and two sums apart, at half their operations.
  friend ComplexDDLanes operator*(const ComplexDDLanes& a, const ComplexDDLanes& b) {
    using namespace dd_lanes_detail;
    const Vector rr = a.re.hi * b.re.hi, ii = a.im.hi * b.im.hi, ri = a.re.hi * b.im.hi, ir = a.im.hi * b.re.hi;
    DDLanes re = two_sum(rr, -ii), im = two_sum(ri, ir);
    re.lo += (product_error(a.re.hi, b.re.hi, rr) - product_error(a.im.hi, b.im.hi, ii)) +
             ((a.re.hi * b.re.lo + a.re.lo * b.re.hi) - (a.im.hi * b.im.lo + a.im.lo * b.im.hi));
    im.lo += (product_error(a.re.hi, b.im.hi, ri) + product_error(a.im.hi, b.re.hi, ir)) +
             ((a.re.hi * b.im.lo + a.re.lo * b.im.hi) + (a.im.hi * b.re.lo + a.im.lo * b.re.hi));
    return {two_sum(re.hi, re.lo), two_sum(im.hi, im.lo)};
  }
  ComplexDDLanes& operator+=(const ComplexDDLanes& b) { return *this = *this + b; }
};

// Lanes from four complex double-double numbers.
inline ComplexDDLanes make_lanes(const ComplexDD& a, const ComplexDD& b, const ComplexDD& c, const ComplexDD& d) {
  using V = DDLanes::Vector;
  return {DDLanes(V{a.re.hi, b.re.hi, c.re.hi, d.re.hi}, V{a.re.lo, b.re.lo, c.re.lo, d.re.lo}),
          DDLanes(V{a.im.hi, b.im.hi, c.im.hi, d.im.hi}, V{a.im.lo, b.im.lo, c.im.lo, d.im.lo})};
}

// 1 / z = conj(z) / |z|^2, by one division and two products.
inline ComplexDDLanes reciprocal(const ComplexDDLanes& z) {
  const DDLanes d = z.re * z.re + z.im * z.im;
  const DDLanes inverse = DDLanes(1.0) / d;
  return {z.re * inverse, -(z.im * inverse)};
}

}  // namespace sixbar::homotopy
