#pragma once
// W complex numbers evaluated in lock-step, stored as a vector of real parts and a vector of imaginary
// parts (GCC/Clang vector extensions: AVX2 registers for W = 4, AVX-512 ones for W = 8, split into
// narrower ones where the CPU has none). A system whose equations share one formula with different
// coefficients (the ten Stephenson II positions, say) evaluates W equations at the cost of about one:
// templated code written for std::complex<double> runs unchanged on ComplexLanes<W>.
#include <complex>

namespace sixbar::homotopy {

// The vector types, one per supported width (GCC does not take a dependent vector_size in a template).
template <int W>
struct LaneVector;
template <>
struct LaneVector<2> {
  typedef double type __attribute__((vector_size(16)));
};
template <>
struct LaneVector<4> {
  typedef double type __attribute__((vector_size(32)));
};
template <>
struct LaneVector<8> {
  typedef double type __attribute__((vector_size(64)));
};

template <int W>
struct ComplexLanes {
  using Vector = typename LaneVector<W>::type;
  static constexpr int kWidth = W;
  Vector re, im;

  ComplexLanes() : re(Vector{}), im(Vector{}) {}
  explicit ComplexLanes(double real) : re(Vector{} + real), im(Vector{}) {}
  explicit ComplexLanes(std::complex<double> z) : re(Vector{} + z.real()), im(Vector{} + z.imag()) {}
  ComplexLanes(Vector r, Vector i) : re(r), im(i) {}

  std::complex<double> lane(int k) const { return {re[k], im[k]}; }
  void set_lane(int k, std::complex<double> z) {
    re[k] = z.real();
    im[k] = z.imag();
  }

  friend ComplexLanes operator+(const ComplexLanes& a, const ComplexLanes& b) { return {a.re + b.re, a.im + b.im}; }
  friend ComplexLanes operator-(const ComplexLanes& a, const ComplexLanes& b) { return {a.re - b.re, a.im - b.im}; }
  friend ComplexLanes operator-(const ComplexLanes& a) { return {-a.re, -a.im}; }
  friend ComplexLanes operator*(const ComplexLanes& a, const ComplexLanes& b) {
    return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
  }
  ComplexLanes& operator+=(const ComplexLanes& b) { return *this = *this + b; }
};

// 1 / z lane by lane, as std::complex division computes it with -fcx-limited-range: conj(z) / |z|^2.
template <int W>
ComplexLanes<W> reciprocal(const ComplexLanes<W>& z) {
  const typename ComplexLanes<W>::Vector d = z.re * z.re + z.im * z.im;
  return ComplexLanes<W>(z.re / d, -z.im / d);
}

}  // namespace sixbar::homotopy
