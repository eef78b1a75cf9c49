#pragma once
// The complex operations of the dense LU with every rounding spelled out as fused multiply-adds, for one
// number and for lanes of four: the compiler may contract a * b + c into an FMA or not, and which product
// it fuses depends on the surrounding code, so the same formula compiled in two places can differ in the
// last bit. With the roundings fixed, DenseLU and BatchLU agree bit for bit, and a path's endpoint does
// not depend on which of them factored its Jacobians. Without FMA hardware nothing can be contracted,
// and plain products and sums are exact to the same formula.
#include <cmath>
#include <complex>

#include "homotopy/complex_lanes.h"

#if defined(__FMA__)
#include <immintrin.h>
#endif

namespace sixbar::homotopy::fused {

using Lanes4 = ComplexLanes<4>;
using Vector4 = Lanes4::Vector;

// a * b + c, rounded once where the CPU has FMA.
#if defined(__FMA__) || defined(FP_FAST_FMA)
inline double fmadd(double a, double b, double c) { return std::fma(a, b, c); }
inline Vector4 fmadd(Vector4 a, Vector4 b, Vector4 c) {
#if defined(__FMA__)
  return _mm256_fmadd_pd(a, b, c);
#else
  for (int l = 0; l < 4; ++l) a[l] = std::fma(a[l], b[l], c[l]);
  return a;
#endif
}
#else
inline double fmadd(double a, double b, double c) { return a * b + c; }
inline Vector4 fmadd(Vector4 a, Vector4 b, Vector4 c) { return a * b + c; }
#endif

// The same formulas for std::complex<double> and for four lanes.
template <class R>
struct Parts {
  R re, im;
};
inline Parts<double> parts(std::complex<double> z) { return {z.real(), z.imag()}; }
inline Parts<Vector4> parts(const Lanes4& z) { return {z.re, z.im}; }
inline std::complex<double> make(double re, double im) { return {re, im}; }
inline Lanes4 make(Vector4 re, Vector4 im) { return {re, im}; }

// |z|^2
template <class Z>
auto abs2(const Z& z) {
  const auto p = parts(z);
  return fmadd(p.re, p.re, p.im * p.im);
}
// a * b
template <class Z>
Z mul(const Z& a, const Z& b) {
  const auto x = parts(a), y = parts(b);
  return make(fmadd(x.re, y.re, -(x.im * y.im)), fmadd(x.re, y.im, x.im * y.re));
}
// c - a * b
template <class Z>
Z mul_sub(const Z& c, const Z& a, const Z& b) {
  const auto x = parts(a), y = parts(b), z = parts(c);
  return make(fmadd(-x.re, y.re, fmadd(x.im, y.im, z.re)), fmadd(-x.re, y.im, fmadd(-x.im, y.re, z.im)));
}
// 1 / z = conj(z) / |z|^2
template <class Z>
Z reciprocal(const Z& z) {
  const auto p = parts(z);
  const auto d = abs2(z);
  return make(p.re / d, -p.im / d);
}

}  // namespace sixbar::homotopy::fused
