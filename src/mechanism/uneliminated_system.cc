#include "mechanism/uneliminated_system.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "homotopy/scalar.h"
#include "mechanism/stephenson_equations.h"

namespace sixbar::mechanism {

namespace {

constexpr int n = kUneliminatedSize;

int private_column(int j, int k) { return kNumUnknowns + 6 * (j - 1) + k; }  // k: R, Rb, T, Tb, U, Ub

template <class T>
void evaluate_uneliminated(const T* y, const T* p, T* f, T* jy, T* jp) {
  if (jy) std::fill(jy, jy + n * n, T(0.0));
  if (jp) std::fill(jp, jp + n * kNumParameters, T(0.0));
  const T one(1.0);
  for (int j = 1; j <= kPositions; ++j) {
    const int row = 7 * (j - 1);
    const T Q = p[index_Q(j)], S = p[index_S(j)], Qb = p[index_Qb(j)], Sb = p[index_Sb(j)];
    for (int half = 0; half < 2; ++half) {
      const int o = 5 * half;  // unknown offset: the barred half uses Cb .. Hb, Rb, Tb, Ub
      const T& C = y[kC + o];
      const T& D = y[kD + o];
      const T& F = y[kF + o];
      const T& G = y[kG + o];
      const T& H = y[kH + o];
      const int cR = private_column(j, half), cT = private_column(j, 2 + half), cU = private_column(j, 4 + half);
      const T &R = y[cR], &Tj = y[cT], &U = y[cU];
      const T& q = half ? Qb : Q;
      const T& s = half ? Sb : S;
      const int r1 = row + 2 * half, r2 = r1 + 1;
      f[r1] = q * C - one + R * (G - C) - s * (D - one) - Tj * (G - D);  // paper eq. 27 (29 barred)
      f[r2] = q * C - one + R * (H - C) - s * (F - one) - U * (H - F);   // paper eq. 28 (30 barred)
      if (jy) {
        jy[r1 + n * (kC + o)] = q - R;
        jy[r1 + n * (kD + o)] = Tj - s;
        jy[r1 + n * (kG + o)] = R - Tj;
        jy[r1 + n * cR] = G - C;
        jy[r1 + n * cT] = D - G;
        jy[r2 + n * (kC + o)] = q - R;
        jy[r2 + n * (kF + o)] = U - s;
        jy[r2 + n * (kH + o)] = R - U;
        jy[r2 + n * cR] = H - C;
        jy[r2 + n * cU] = F - H;
      }
      if (jp) {
        const int cq = half ? index_Qb(j) : index_Q(j), cs = half ? index_Sb(j) : index_S(j);
        jp[r1 + n * cq] = C;
        jp[r1 + n * cs] = one - D;
        jp[r2 + n * cq] = C;
        jp[r2 + n * cs] = one - F;
      }
    }
    for (int k = 0; k < 3; ++k) {  // R Rb = 1, T Tb = 1, U Ub = 1 (paper eq. 32-34)
      const int r = row + 4 + k, c0 = private_column(j, 2 * k), c1 = c0 + 1;
      f[r] = y[c0] * y[c1] - one;
      if (jy) {
        jy[r + n * c0] = y[c1];
        jy[r + n * c1] = y[c0];
      }
    }
  }
}

}  // namespace

void UneliminatedSystem::evaluate(const Complex* y, const Complex* p, Complex* f, Complex* jy, Complex* jp) const {
  evaluate_uneliminated(y, p, f, jy, jp);
}

void UneliminatedSystem::evaluate(const homotopy::ComplexDD* y, const homotopy::ComplexDD* p,
                                  homotopy::ComplexDD* f, homotopy::ComplexDD* jy,
                                  homotopy::ComplexDD* jp) const {
  evaluate_uneliminated(y, p, f, jy, jp);
}

std::vector<Complex> lift_unknowns(const Unknowns& x, const Parameters& p) {
  std::vector<Complex> y(n);
  std::copy(x.begin(), x.end(), y.begin());
  for (int j = 1; j <= kPositions; ++j) {
    const auto e = equation_parts(x.data(), p[index_Q(j)], p[index_S(j)], p[index_Qb(j)], p[index_Sb(j)]);
    const Complex R = e.N / e.Delta, Rb = e.Nb / e.Delta;  // corrected eq. 38 by Cramer's rule
    y[private_column(j, 0)] = R;
    y[private_column(j, 1)] = Rb;
    y[private_column(j, 2)] = (e.b + R * e.a) / e.f;
    y[private_column(j, 3)] = (e.bb + Rb * e.ab) / e.fb;
    y[private_column(j, 4)] = (e.d + R * e.c) / e.g;
    y[private_column(j, 5)] = (e.db + Rb * e.cb) / e.gb;
  }
  return y;
}

Unknowns project_unknowns(const Complex* y) {
  Unknowns x;
  std::copy(y, y + kNumUnknowns, x.begin());
  return x;
}

template <class Scalar>
BlockArrowSolver<Scalar>::BlockArrowSolver() : schur_(kShared) {}

template <class Scalar>
bool BlockArrowSolver<Scalar>::factor(const Scalar* a) {
  using homotopy::abs2;
  for (int j = 0; j < kPositions; ++j) {
    auto& m = blocks_[j];
    const int row0 = kRows * j, col0 = kShared + kPrivate * j;
    for (int r = 0; r < kRows; ++r) {
      for (int k = 0; k < kPrivate; ++k) m[r * kCols + k] = a[(row0 + r) + n * (col0 + k)];
      for (int k = 0; k < kShared; ++k) m[r * kCols + kPrivate + k] = a[(row0 + r) + n * k];
    }
    for (int k = 0; k < kPrivate; ++k) {
      int pivot = k;
      for (int r = k + 1; r < kRows; ++r)
        if (abs2(m[r * kCols + k]) > abs2(m[pivot * kCols + k])) pivot = r;
      const double size = abs2(m[pivot * kCols + k]);
      if (!(size > 0) || !std::isfinite(size)) return false;
      pivots_[j][k] = pivot;
      // Earlier multipliers stay in place: solve() applies swap and elimination step by step.
      if (pivot != k)
        for (int c = k; c < kCols; ++c) std::swap(m[k * kCols + c], m[pivot * kCols + c]);
      const Scalar inv = Scalar(1.0) / m[k * kCols + k];
      for (int r = k + 1; r < kRows; ++r) {
        const Scalar factor = m[r * kCols + k] * inv;
        m[r * kCols + k] = factor;  // the multiplier, kept for solve()
        for (int c = k + 1; c < kCols; ++c) m[r * kCols + c] -= factor * m[k * kCols + c];
      }
    }
    // The last row is now free of private unknowns: one row of the Schur complement.
    for (int k = 0; k < kShared; ++k) schur_matrix_[j + kShared * k] = m[(kRows - 1) * kCols + kPrivate + k];
  }
  return schur_.factor(schur_matrix_.data());
}

template <class Scalar>
void BlockArrowSolver<Scalar>::solve(Scalar* b) const {
  Scalar rhs[kShared];
  for (int j = 0; j < kPositions; ++j) {
    const auto& m = blocks_[j];
    Scalar* bj = work_.data() + kRows * j;
    for (int r = 0; r < kRows; ++r) bj[r] = b[kRows * j + r];
    for (int k = 0; k < kPrivate; ++k) {
      std::swap(bj[k], bj[pivots_[j][k]]);
      for (int r = k + 1; r < kRows; ++r) bj[r] -= m[r * kCols + k] * bj[k];
    }
    rhs[j] = bj[kRows - 1];
  }
  schur_.solve(rhs);  // the shared unknowns
  for (int k = 0; k < kShared; ++k) b[k] = rhs[k];
  for (int j = 0; j < kPositions; ++j) {
    const auto& m = blocks_[j];
    const Scalar* bj = work_.data() + kRows * j;
    Scalar z[kPrivate];
    for (int k = kPrivate - 1; k >= 0; --k) {
      Scalar s = bj[k];
      for (int c = 0; c < kShared; ++c) s -= m[k * kCols + kPrivate + c] * rhs[c];
      for (int c = k + 1; c < kPrivate; ++c) s -= m[k * kCols + c] * z[c];
      z[k] = s / m[k * kCols + k];
    }
    for (int k = 0; k < kPrivate; ++k) b[kShared + kPrivate * j + k] = z[k];
  }
}

template class BlockArrowSolver<Complex>;
template class BlockArrowSolver<homotopy::ComplexDD>;

}  // namespace sixbar::mechanism
