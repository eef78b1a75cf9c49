#pragma once
// Double-double arithmetic (about 32 significant digits) for the second, higher-precision pass of the
// tracker and for endpoint refinement (docs/equations.md §7). Error-free transformations after Dekker and Knuth;
// products use std::fma, so they are exact whatever the compiler's contraction setting.
#include <cmath>
#include <complex>
#include <string>

namespace sixbar::homotopy {

struct DD {
  double hi = 0, lo = 0;

  constexpr DD() = default;
  constexpr DD(double x) : hi(x), lo(0) {}  // NOLINT: implicit on purpose, like a built-in widening
  constexpr DD(double h, double l) : hi(h), lo(l) {}

  explicit operator double() const { return hi + lo; }
};

namespace dd_detail {
inline DD two_sum(double a, double b) {
  double s = a + b;
  double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
inline DD quick_two_sum(double a, double b) {
  double s = a + b;
  return {s, b - (s - a)};
}
inline DD two_prod(double a, double b) {
  double p = a * b;
  return {p, std::fma(a, b, -p)};
}
}  // namespace dd_detail

inline DD operator-(DD a) { return {-a.hi, -a.lo}; }

inline DD operator+(DD a, DD b) {
  DD s = dd_detail::two_sum(a.hi, b.hi);
  DD t = dd_detail::two_sum(a.lo, b.lo);
  s.lo += t.hi;
  s = dd_detail::quick_two_sum(s.hi, s.lo);
  s.lo += t.lo;
  return dd_detail::quick_two_sum(s.hi, s.lo);
}
inline DD operator-(DD a, DD b) { return a + (-b); }

inline DD operator*(DD a, DD b) {
  DD p = dd_detail::two_prod(a.hi, b.hi);
  p.lo += a.hi * b.lo + a.lo * b.hi;
  return dd_detail::quick_two_sum(p.hi, p.lo);
}

inline DD operator/(DD a, DD b) {
  double q1 = a.hi / b.hi;
  DD r = a - DD(q1) * b;
  double q2 = r.hi / b.hi;
  r = r - DD(q2) * b;
  double q3 = r.hi / b.hi;
  return DD(dd_detail::quick_two_sum(q1, q2)) + DD(q3);
}

inline DD& operator+=(DD& a, DD b) { return a = a + b; }
inline DD& operator-=(DD& a, DD b) { return a = a - b; }
inline DD& operator*=(DD& a, DD b) { return a = a * b; }
inline DD& operator/=(DD& a, DD b) { return a = a / b; }

inline bool operator<(DD a, DD b) { return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo); }
inline bool operator>(DD a, DD b) { return b < a; }
inline bool operator==(DD a, DD b) { return a.hi == b.hi && a.lo == b.lo; }

inline DD abs(DD a) { return a.hi < 0 ? -a : a; }

// One Newton step on the double square root doubles its digits.
inline DD sqrt(DD a) {
  if (a.hi <= 0) return DD(a.hi == 0 ? 0.0 : std::sqrt(a.hi));  // NaN for negatives, as std::sqrt
  double q = std::sqrt(a.hi);
  DD r = a - dd_detail::two_prod(q, q);
  return dd_detail::quick_two_sum(q, r.hi / (2 * q));
}

// Complex double-double. Not std::complex<DD>: the standard leaves that unspecified.
struct ComplexDD {
  DD re, im;

  constexpr ComplexDD() = default;
  constexpr ComplexDD(DD r) : re(r), im(0.0) {}  // NOLINT
  constexpr ComplexDD(double r) : re(r), im(0.0) {}  // NOLINT
  constexpr ComplexDD(DD r, DD i) : re(r), im(i) {}
  ComplexDD(std::complex<double> z) : re(z.real()), im(z.imag()) {}  // NOLINT

  explicit operator std::complex<double>() const { return {double(re), double(im)}; }
};

inline ComplexDD operator-(const ComplexDD& a) { return {-a.re, -a.im}; }
inline ComplexDD operator+(const ComplexDD& a, const ComplexDD& b) { return {a.re + b.re, a.im + b.im}; }
inline ComplexDD operator-(const ComplexDD& a, const ComplexDD& b) { return {a.re - b.re, a.im - b.im}; }
inline ComplexDD operator*(const ComplexDD& a, const ComplexDD& b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
inline DD norm(const ComplexDD& a) { return a.re * a.re + a.im * a.im; }
inline ComplexDD conj(const ComplexDD& a) { return {a.re, -a.im}; }
inline ComplexDD operator/(const ComplexDD& a, const ComplexDD& b) {
  DD d = norm(b);
  ComplexDD n = a * conj(b);
  return {n.re / d, n.im / d};
}
inline ComplexDD& operator+=(ComplexDD& a, const ComplexDD& b) { return a = a + b; }
inline ComplexDD& operator-=(ComplexDD& a, const ComplexDD& b) { return a = a - b; }
inline ComplexDD& operator*=(ComplexDD& a, const ComplexDD& b) { return a = a * b; }
inline ComplexDD& operator/=(ComplexDD& a, const ComplexDD& b) { return a = a / b; }
inline DD abs(const ComplexDD& a) { return sqrt(norm(a)); }
inline bool operator==(const ComplexDD& a, const ComplexDD& b) { return a.re == b.re && a.im == b.im; }

// Overloads that let code templated on the scalar call conj/norm/abs on either type.
inline std::complex<double> to_double(const ComplexDD& z) { return std::complex<double>(z); }
inline std::complex<double> to_double(const std::complex<double>& z) { return z; }

// Decimal text with `digits` significant digits (up to 32), e.g. "1.2345...e-03".
std::string to_string(DD x, int digits = 32);
// Parses a decimal number to full double-double precision; throws std::invalid_argument.
DD parse_dd(const std::string& text);

}  // namespace sixbar::homotopy
