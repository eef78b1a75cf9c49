#pragma once
// Test systems with known solution counts, each written once for Complex and ComplexDD: a system derives
// from TestSystem<Self> and implements `template <class S> void eval(x, p, f, jx, jp) const` with the
// column-major Jacobian convention of System::evaluate.
#include <complex>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <string>
#include <vector>

#include "homotopy/system.h"

namespace sixbar::homotopy::testing {

template <class Derived>
class TestSystem : public System {
 public:
  void evaluate(const Complex* x, const Complex* p, Complex* f, Complex* jx, Complex* jp) const override {
    static_cast<const Derived*>(this)->eval(x, p, f, jx, jp);
  }
  void evaluate(const ComplexDD* x, const ComplexDD* p, ComplexDD* f, ComplexDD* jx, ComplexDD* jp) const override {
    static_cast<const Derived*>(this)->eval(x, p, f, jx, jp);
  }
};

// sum_k c_k x^k, by Horner's rule.
class Univariate : public TestSystem<Univariate> {
 public:
  explicit Univariate(std::vector<Complex> coefficients) : c_(std::move(coefficients)) {}
  int num_variables() const override { return 1; }
  int num_parameters() const override { return 0; }
  std::string name() const override { return "univariate"; }
  std::vector<int> degrees() const override { return {static_cast<int>(c_.size()) - 1}; }
  template <class S>
  void eval(const S* x, const S*, S* f, S* jx, S*) const {
    S v(0.0), d(0.0);
    for (std::size_t k = c_.size(); k-- > 0;) {
      d = d * x[0] + v;
      v = v * x[0] + S(c_[k]);
    }
    f[0] = v;
    if (jx) jx[0] = d;
  }

 private:
  std::vector<Complex> c_;
};

// Rounding noise that never cancels: a unit roundoff of S (2^-53 in double, 2^-106 in double-double)
// with a sign and a size in [0.5, 1) drawn from every bit of z (splitmix64). The rounding error of a real
// computation can vanish at lucky points, where a path then converges by chance; this one cannot, so what
// the noise tests assert does not hang on the last bits of other arithmetic.
inline double roundoff_jitter(std::initializer_list<double> bits_of, double unit) {
  std::uint64_t z = 0;
  for (double v : bits_of) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    z = (z ^ b) + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
  }
  const double size = 0.5 + 0.5 * static_cast<double>(z >> 11) * 0x1.0p-53;
  return (z & 1 ? size : -size) * unit;
}
inline double roundoff_of(const Complex& z) { return roundoff_jitter({z.real(), z.imag()}, 0x1.0p-53); }
inline double roundoff_of(const ComplexDD& z) {
  return roundoff_jitter({z.re.hi, z.re.lo, z.im.hi, z.im.lo}, 0x1.0p-106);
}

// (x - 1.1)(x - 2.3) plus rounding noise of K |x|^2 unit roundoffs (roundoff_of): in double (eps ~ 1e-16)
// Newton cannot converge for K = 1e13, in double-double (eps ~ 1e-32) it can. With m, the derivative
// carries m times that noise too (relative noise 0.1..0.3 for K = 1e9, m = 1e6): in double the chord
// iteration then contracts erratically however exact its residual.
class NoisyQuadratic : public TestSystem<NoisyQuadratic> {
 public:
  explicit NoisyQuadratic(double k, double m = 0) : k_(k), m_(m) {}
  int num_variables() const override { return 1; }
  int num_parameters() const override { return 0; }
  std::vector<int> degrees() const override { return {2}; }
  template <class S>
  void eval(const S* x, const S*, S* f, S* jx, S*) const {
    const S noise = S(k_ * roundoff_of(x[0])) * (x[0] * x[0]);
    f[0] = (x[0] - S(1.1)) * (x[0] - S(2.3)) + noise;
    if (jx) jx[0] = S(2.0) * x[0] - S(3.4) + S(m_) * noise;
  }

 private:
  double k_, m_;
};

// x^2 + y^2 = 5, x y = 2: solutions (1, 2), (2, 1), (-1, -2), (-2, -1), all nonsingular.
class CircleHyperbola : public TestSystem<CircleHyperbola> {
 public:
  int num_variables() const override { return 2; }
  int num_parameters() const override { return 0; }
  std::vector<int> degrees() const override { return {2, 2}; }
  template <class S>
  void eval(const S* x, const S*, S* f, S* jx, S*) const {
    f[0] = x[0] * x[0] + x[1] * x[1] - S(5.0);
    f[1] = x[0] * x[1] - S(2.0);
    if (jx) {
      jx[0] = S(2.0) * x[0], jx[1] = x[1];
      jx[2] = S(2.0) * x[1], jx[3] = x[0];
    }
  }
};

// x y = 1, x y + x = 2: the one finite solution (1, 1) is nonsingular; 3 of the 4 Bezout paths diverge.
class OneFiniteThreeAtInfinity : public TestSystem<OneFiniteThreeAtInfinity> {
 public:
  int num_variables() const override { return 2; }
  int num_parameters() const override { return 0; }
  std::vector<int> degrees() const override { return {2, 2}; }
  template <class S>
  void eval(const S* x, const S*, S* f, S* jx, S*) const {
    f[0] = x[0] * x[1] - S(1.0);
    f[1] = x[0] * x[1] + x[0] - S(2.0);
    if (jx) {
      jx[0] = x[1], jx[1] = x[1] + S(1.0);
      jx[2] = x[0], jx[3] = x[0];
    }
  }
};

// katsura-n: n + 1 unknowns u_0..u_n (u_{-k} = u_k, u_k = 0 for k > n); sum_{k=-n}^{n} u_k = 1 and
// sum_k u_k u_{m-k} = u_m for m = 0..n-1. 2^n solutions, all finite and nonsingular. With parameters
// (`shifted`), equation i gets + p_i: a generic member of the same family, for parameter homotopies.
class Katsura : public TestSystem<Katsura> {
 public:
  explicit Katsura(int n, bool shifted = false) : n_(n), shifted_(shifted) {}
  int num_variables() const override { return n_ + 1; }
  int num_parameters() const override { return shifted_ ? n_ + 1 : 0; }
  std::string name() const override { return "katsura-" + std::to_string(n_); }
  std::vector<int> degrees() const override {
    std::vector<int> d{1};  // the linear equation, then n quadratics
    d.resize(n_ + 1, 2);
    return d;
  }
  template <class S>
  void eval(const S* x, const S* p, S* f, S* jx, S* jp) const {
    const int N = n_ + 1;
    auto u = [&](int k) { k = k < 0 ? -k : k; return k <= n_ ? x[k] : S(0.0); };
    if (jx)
      for (int k = 0; k < N * N; ++k) jx[k] = S(0.0);
    // Linear equation first (degree 1).
    S s = x[0] - S(1.0);
    for (int k = 1; k <= n_; ++k) s += S(2.0) * x[k];
    f[0] = s;
    if (jx) {
      jx[0] = S(1.0);
      for (int k = 1; k <= n_; ++k) jx[0 + N * k] = S(2.0);
    }
    for (int m = 0; m < n_; ++m) {
      const int row = m + 1;
      S v = -x[m];
      for (int k = -n_; k <= n_; ++k) {
        const int a = k < 0 ? -k : k, b = (m - k) < 0 ? k - m : m - k;
        if (b > n_) continue;
        v += u(k) * u(m - k);
        if (jx) {
          jx[row + N * a] += u(m - k);
          jx[row + N * b] += u(k);
        }
      }
      f[row] = v;
      if (jx) jx[row + N * m] -= S(1.0);
    }
    if (shifted_) {
      for (int i = 0; i < N; ++i) f[i] += p[i];
      if (jp)
        for (int i = 0; i < N * N; ++i) jp[i] = S(i % (N + 1) == 0 ? 1.0 : 0.0);
    }
  }

 private:
  int n_;
  bool shifted_;
};

// cyclic-n: f_k = sum_{i=0}^{n-1} prod_{j=0}^{k-1} x_{(i+j) mod n} for k = 1..n-1, f_n = prod x - 1.
// cyclic-5 has 70 solutions, cyclic-6 156, cyclic-7 924 (all nonsingular), Bezout n!.
class Cyclic : public TestSystem<Cyclic> {
 public:
  explicit Cyclic(int n) : n_(n) {}
  int num_variables() const override { return n_; }
  int num_parameters() const override { return 0; }
  std::string name() const override { return "cyclic-" + std::to_string(n_); }
  std::vector<int> degrees() const override {
    std::vector<int> d(n_);
    for (int k = 0; k < n_; ++k) d[k] = k + 1;
    return d;
  }
  template <class S>
  void eval(const S* x, const S*, S* f, S* jx, S*) const {
    const int n = n_;
    S xx[64];  // x twice over, so that windows x_i .. x_{i+k-1} need no index wrap-around
    for (int i = 0; i < n; ++i) xx[i] = xx[i + n] = x[i];
    for (int k = 0; k < n; ++k) f[k] = S(0.0);
    if (jx)
      for (int k = 0; k < n * n; ++k) jx[k] = S(0.0);
    S prefix[33];  // prefix[j] = x_i ... x_{i+j-1}
    for (int i = 0; i < n; ++i) {
      prefix[0] = S(1.0);
      for (int j = 0; j < n; ++j) prefix[j + 1] = prefix[j] * xx[i + j];
      const int terms_up_to = i == 0 ? n : n - 1;  // the product of all n appears once, in f_n
      for (int k = 1; k <= terms_up_to; ++k) f[k - 1] += prefix[k];
      if (!jx) continue;
      // d(prefix[k]) / d x_{i+j} = prefix[j] * (x_{i+j+1} ... x_{i+k-1}), accumulated over k.
      for (int j = 0; j < terms_up_to; ++j) {
        const int column = n * ((i + j) % n);
        S q(1.0);
        for (int k = j + 1; k <= terms_up_to; ++k) {
          jx[(k - 1) + column] += prefix[j] * q;
          q *= xx[i + k];
        }
      }
    }
    f[n - 1] -= S(1.0);
  }

 private:
  int n_;
};

}  // namespace sixbar::homotopy::testing
