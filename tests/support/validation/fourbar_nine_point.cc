#include "support/validation/fourbar_nine_point.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace sixbar::validation {

namespace {

constexpr int n24 = kNinePointUnknowns;
constexpr int n8 = kDyadUnknowns;

// One dyad equation (header) of position j with moving pivot v, ground pivot g and its derivatives by
// (v, g, vb, gb, gamma, gammab, delta, deltab), in that order, when d is non-null.
template <class T>
T dyad_equation(const T& v, const T& g, const T& vb, const T& gb, const T& gamma, const T& gammab,
                const T& delta, const T& deltab, T* d) {
  const T db_gb = deltab - gb, d_g = delta - g;
  if (d) {
    d[0] = deltab + gamma * db_gb;
    d[1] = -(deltab + gammab * vb);
    d[2] = delta + gammab * d_g;
    d[3] = -(delta + gamma * v);
    d[4] = v * db_gb;
    d[5] = vb * d_g;
    d[6] = deltab + (vb - gb) + gammab * vb;
    d[7] = delta + (v - g) + gamma * v;
  }
  return delta * deltab + delta * (vb - gb) + deltab * (v - g) + gamma * v * db_gb + gammab * vb * d_g;
}

template <class T>
void evaluate_standard(const T* x, const T* p, T* f, T* jx, T* jp) {
  constexpr int P = kNinePointPositions;
  if (jx) std::fill(jx, jx + n24 * n24, T(0.0));
  if (jp) std::fill(jp, jp + n24 * kNinePointParameters, T(0.0));
  T d[8];
  for (int j = 1; j <= P; ++j) {
    const int ig = index_gamma(j), igb = index_gammab(j), il = index_delta(j), ilb = index_deltab(j);
    const T &gamma = x[ig], &gammab = x[igb], &delta = p[il], &deltab = p[ilb];
    for (int dyad = 0; dyad < 2; ++dyad) {
      const int iv = dyad == 0 ? kX : kY, ig0 = dyad == 0 ? kA : kB;
      const int ivb = dyad == 0 ? kXb : kYb, igb0 = dyad == 0 ? kAb : kBb;
      const int row = dyad * P + j - 1;
      f[row] = dyad_equation(x[iv], x[ig0], x[ivb], x[igb0], gamma, gammab, delta, deltab,
                             (jx || jp) ? d : nullptr);
      if (jx) {
        jx[row + n24 * iv] = d[0];
        jx[row + n24 * ig0] = d[1];
        jx[row + n24 * ivb] = d[2];
        jx[row + n24 * igb0] = d[3];
        jx[row + n24 * ig] = d[4];
        jx[row + n24 * igb] = d[5];
      }
      if (jp) {
        jp[row + n24 * il] = d[6];
        jp[row + n24 * ilb] = d[7];
      }
    }
    const int row = 2 * P + j - 1;
    f[row] = gamma * gammab + gamma + gammab;
    if (jx) {
      jx[row + n24 * ig] = gammab + T(1.0);
      jx[row + n24 * igb] = gamma + T(1.0);
    }
  }
}

// The parts of the eliminated equation of one position (header): the dyad equations read
// A11 gamma + A12 gammab = -c1, A21 gamma + A22 gammab = -c2.
template <class T>
struct EliminatedParts {
  T c1, c2, A11, A12, A21, A22, Delta, N, Nb, E;
};

template <class T>
EliminatedParts<T> eliminated_parts(const T* x, const T& delta, const T& deltab) {
  EliminatedParts<T> e;
  const T dd = delta * deltab;
  e.c1 = dd + delta * (x[kXb] - x[kAb]) + deltab * (x[kX] - x[kA]);
  e.c2 = dd + delta * (x[kYb] - x[kBb]) + deltab * (x[kY] - x[kB]);
  e.A11 = x[kX] * (deltab - x[kAb]);
  e.A12 = x[kXb] * (delta - x[kA]);
  e.A21 = x[kY] * (deltab - x[kBb]);
  e.A22 = x[kYb] * (delta - x[kB]);
  e.Delta = e.A11 * e.A22 - e.A12 * e.A21;
  e.N = e.c2 * e.A12 - e.c1 * e.A22;   // gamma = N / Delta
  e.Nb = e.c1 * e.A21 - e.c2 * e.A11;  // gammab = Nb / Delta
  e.E = e.N * e.Nb + e.Delta * (e.N + e.Nb);
  return e;
}

// E_j with dE_j/dx (8 values) and dE_j/d(delta, deltab) by reverse accumulation through the parts.
template <class T>
T eliminated_equation(const T* x, const T& delta, const T& deltab, T* dx, T* dp) {
  const EliminatedParts<T> e = eliminated_parts(x, delta, deltab);
  if (!dx && !dp) return e.E;
  const T wN = e.Nb + e.Delta, wNb = e.N + e.Delta, wD = e.N + e.Nb;
  const T wA11 = wD * e.A22 - wNb * e.c2;
  const T wA22 = wD * e.A11 - wN * e.c1;
  const T wA12 = wN * e.c2 - wD * e.A21;
  const T wA21 = wNb * e.c1 - wD * e.A12;
  const T wc1 = wNb * e.A21 - wN * e.A22;
  const T wc2 = wN * e.A12 - wNb * e.A11;
  if (dx) {
    dx[kX] = wA11 * (deltab - x[kAb]) + wc1 * deltab;
    dx[kA] = -(wA12 * x[kXb] + wc1 * deltab);
    dx[kXb] = wA12 * (delta - x[kA]) + wc1 * delta;
    dx[kAb] = -(wA11 * x[kX] + wc1 * delta);
    dx[kY] = wA21 * (deltab - x[kBb]) + wc2 * deltab;
    dx[kB] = -(wA22 * x[kYb] + wc2 * deltab);
    dx[kYb] = wA22 * (delta - x[kB]) + wc2 * delta;
    dx[kBb] = -(wA21 * x[kY] + wc2 * delta);
  }
  if (dp) {
    dp[0] = wA12 * x[kXb] + wA22 * x[kYb] + wc1 * (deltab + x[kXb] - x[kAb]) + wc2 * (deltab + x[kYb] - x[kBb]);
    dp[1] = wA11 * x[kX] + wA21 * x[kY] + wc1 * (delta + x[kX] - x[kA]) + wc2 * (delta + x[kY] - x[kB]);
  }
  return e.E;
}

template <class T>
void evaluate_eliminated(const T* x, const T* p, T* f, T* jx, T* jp) {
  if (jp) std::fill(jp, jp + n8 * kNinePointParameters, T(0.0));
  T dx[n8], dp[2];
  for (int j = 1; j <= kNinePointPositions; ++j) {
    const int row = j - 1, il = index_delta(j), ilb = index_deltab(j);
    f[row] = eliminated_equation(x, p[il], p[ilb], jx ? dx : nullptr, jp ? dp : nullptr);
    if (jx)
      for (int k = 0; k < n8; ++k) jx[row + n8 * k] = dx[k];
    if (jp) {
      jp[row + n8 * il] = dp[0];
      jp[row + n8 * ilb] = dp[1];
    }
  }
}

}  // namespace

std::vector<int> NinePointSystem::degrees() const {
  std::vector<int> d(n24, 3);
  std::fill(d.begin() + 2 * kNinePointPositions, d.end(), 2);
  return d;
}

void NinePointSystem::evaluate(const Complex* x, const Complex* p, Complex* f, Complex* jx, Complex* jp) const {
  evaluate_standard(x, p, f, jx, jp);
}

void NinePointSystem::evaluate(const ComplexDD* x, const ComplexDD* p, ComplexDD* f, ComplexDD* jx,
                               ComplexDD* jp) const {
  evaluate_standard(x, p, f, jx, jp);
}

void NinePointEliminatedSystem::evaluate(const Complex* x, const Complex* p, Complex* f, Complex* jx,
                                         Complex* jp) const {
  evaluate_eliminated(x, p, f, jx, jp);
}

void NinePointEliminatedSystem::evaluate(const ComplexDD* x, const ComplexDD* p, ComplexDD* f, ComplexDD* jx,
                                         ComplexDD* jp) const {
  evaluate_eliminated(x, p, f, jx, jp);
}

double relative_residual(const Complex* x, const Complex* p) {
  Complex f[n24];
  evaluate_standard(x, p, f, static_cast<Complex*>(nullptr), static_cast<Complex*>(nullptr));
  double worst = 0;
  auto relative = [](Complex value, double scale) { return std::abs(value) / (scale > 0 ? scale : 1.0); };
  for (int j = 1; j <= kNinePointPositions; ++j) {
    const Complex gamma = x[index_gamma(j)], gammab = x[index_gammab(j)];
    const Complex delta = p[index_delta(j)], deltab = p[index_deltab(j)];
    for (int dyad = 0; dyad < 2; ++dyad) {
      const Complex v = x[dyad == 0 ? kX : kY], g = x[dyad == 0 ? kA : kB];
      const Complex vb = x[dyad == 0 ? kXb : kYb], gb = x[dyad == 0 ? kAb : kBb];
      const double scale = std::abs(delta * deltab) + std::abs(delta * (vb - gb)) + std::abs(deltab * (v - g)) +
                           std::abs(gamma * v * (deltab - gb)) + std::abs(gammab * vb * (delta - g));
      worst = std::max(worst, relative(f[dyad * kNinePointPositions + j - 1], scale));
    }
    const double scale = std::abs(gamma * gammab) + std::abs(gamma) + std::abs(gammab);
    worst = std::max(worst, relative(f[2 * kNinePointPositions + j - 1], scale));
  }
  return worst;
}

double relative_residual_eliminated(const Complex* x, const Complex* p) {
  // The scale bounds the magnitude of every term, bottom up through the parts (the parts themselves cancel:
  // |E| may be far below |N Nb| where the problem is ill-conditioned, while the terms are not).
  double worst = 0;
  for (int j = 1; j <= kNinePointPositions; ++j) {
    const Complex delta = p[index_delta(j)], deltab = p[index_deltab(j)];
    const auto e = eliminated_parts(x, delta, deltab);
    const double dd = std::abs(delta * deltab);
    const double c1 = dd + std::abs(delta) * std::abs(x[kXb] - x[kAb]) + std::abs(deltab) * std::abs(x[kX] - x[kA]);
    const double c2 = dd + std::abs(delta) * std::abs(x[kYb] - x[kBb]) + std::abs(deltab) * std::abs(x[kY] - x[kB]);
    const double A11 = std::abs(e.A11), A12 = std::abs(e.A12), A21 = std::abs(e.A21), A22 = std::abs(e.A22);
    const double N = c2 * A12 + c1 * A22, Nb = c1 * A21 + c2 * A11, Delta = A11 * A22 + A12 * A21;
    const double scale = N * Nb + Delta * (N + Nb);
    worst = std::max(worst, std::abs(e.E) / (scale > 0 ? scale : 1.0));
  }
  return worst;
}

bool lift_rotations(const Complex* x8, const Complex* p, Complex* x24) {
  std::copy(x8, x8 + n8, x24);
  for (int j = 1; j <= kNinePointPositions; ++j) {
    const auto e = eliminated_parts(x8, p[index_delta(j)], p[index_deltab(j)]);
    const double scale = std::abs(e.A11 * e.A22) + std::abs(e.A12 * e.A21);
    if (!(std::abs(e.Delta) > 1e-14 * scale)) return false;
    x24[index_gamma(j)] = e.N / e.Delta;
    x24[index_gammab(j)] = e.Nb / e.Delta;
  }
  return true;
}

NinePointStartPair random_nine_point_start_pair(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  NinePointStartPair pair;
  pair.x.assign(n24, 0.0);
  pair.parameters.assign(kNinePointParameters, 0.0);
  for (int k = 0; k < n8; ++k) pair.x[k] = Complex(g(rng), g(rng));
  Complex* x = pair.x.data();
  for (int j = 1; j <= kNinePointPositions; ++j) {
    // A random rotation (not on the unit circle: the complex problem), gammab from the unit equation.
    const Complex theta = std::polar(std::exp(0.3 * g(rng)), 3.0 * g(rng));
    const Complex gamma = theta - 1.0, gammab = 1.0 / theta - 1.0;
    x[index_gamma(j)] = gamma;
    x[index_gammab(j)] = gammab;
    // Dyad k: delta deltab + al_k delta + be_k deltab + ka_k = 0 (header, grouped by delta and deltab).
    auto coefficients = [&](int v, int a, int vb, int ab, Complex* al, Complex* be, Complex* ka) {
      *al = (1.0 + gammab) * x[vb] - x[ab];
      *be = (1.0 + gamma) * x[v] - x[a];
      *ka = -(gamma * x[v] * x[ab] + gammab * x[vb] * x[a]);
    };
    Complex al1, be1, ka1, al2, be2, ka2;
    coefficients(kX, kA, kXb, kAb, &al1, &be1, &ka1);
    coefficients(kY, kB, kYb, kBb, &al2, &be2, &ka2);
    // The difference gives deltab = u delta + w; dyad 1 then reads u delta^2 + (w + al1 + be1 u) delta + ...
    const Complex u = -(al1 - al2) / (be1 - be2), w = -(ka1 - ka2) / (be1 - be2);
    const Complex qa = u, qb = w + al1 + be1 * u, qc = be1 * w + ka1;
    const Complex root = std::sqrt(qb * qb - 4.0 * qa * qc);
    // The larger-magnitude denominator avoids cancellation; the two roots are the two assemblies.
    const Complex den = std::abs(-qb + root) > std::abs(-qb - root) ? -qb + root : -qb - root;
    Complex delta = 2.0 * qc / den;
    if (g(rng) > 0) delta = den / (2.0 * qa);
    Complex deltab = u * delta + w;
    // Newton on the two dyad equations in (delta, deltab) removes the round-off of the closed form.
    for (int it = 0; it < 4; ++it) {
      Complex d1[8], d2[8];
      const Complex f1 = dyad_equation(x[kX], x[kA], x[kXb], x[kAb], gamma, gammab, delta, deltab, d1);
      const Complex f2 = dyad_equation(x[kY], x[kB], x[kYb], x[kBb], gamma, gammab, delta, deltab, d2);
      const Complex det = d1[6] * d2[7] - d1[7] * d2[6];
      delta -= (f1 * d2[7] - f2 * d1[7]) / det;
      deltab -= (d1[6] * f2 - d2[6] * f1) / det;
    }
    pair.parameters[index_delta(j)] = delta;
    pair.parameters[index_deltab(j)] = deltab;
  }
  return pair;
}

}  // namespace sixbar::validation
