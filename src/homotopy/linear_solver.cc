#include "homotopy/linear_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "homotopy/fused.h"
#include "homotopy/scalar.h"

namespace sixbar::homotopy {
namespace {

// In double, every rounding is fixed (homotopy/fused.h), so that BatchLU's lanes agree with DenseLU bit
// for bit; double-double keeps its own arithmetic.
template <class S>
constexpr bool kIsDouble = std::is_same_v<S, std::complex<double>>;
template <class S>
double magnitude2(const S& z) {
  if constexpr (kIsDouble<S>) return fused::abs2(z);
  else return abs2(z);
}
template <class S>
S product(const S& a, const S& b) {
  if constexpr (kIsDouble<S>) return fused::mul(a, b);
  else return a * b;
}
template <class S>
S minus_product(const S& c, const S& a, const S& b) {
  if constexpr (kIsDouble<S>) return fused::mul_sub(c, a, b);
  else return c - a * b;
}
template <class S>
S inverse(const S& z) {
  if constexpr (kIsDouble<S>) return fused::reciprocal(z);
  else return S(1.0) / z;
}

}  // namespace

template <class Scalar>
DenseLU<Scalar>::DenseLU(int n) : n_(n), lu_(static_cast<std::size_t>(n) * n), pivot_(n), inv_diag_(n) {}

template <class Scalar>
bool DenseLU<Scalar>::factor(const Scalar* a) {
  const int n = n_;
  std::copy(a, a + static_cast<std::size_t>(n) * n, lu_.begin());
  Scalar* m = lu_.data();
  double max_pivot = 0, min_pivot = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    // Partial pivoting: the largest entry of column k at or below the diagonal.
    int p = k;
    double best = magnitude2(m[k + n * k]);
    for (int i = k + 1; i < n; ++i) {
      double v = magnitude2(m[i + n * k]);
      if (v > best) best = v, p = i;
    }
    if (!(best > 0) || !std::isfinite(best)) return false;
    pivot_[k] = p;
    if (p != k)
      for (int j = 0; j < n; ++j) std::swap(m[k + n * j], m[p + n * j]);
    max_pivot = std::max(max_pivot, best);
    min_pivot = std::min(min_pivot, best);
    const Scalar inv = inverse(m[k + n * k]);
    inv_diag_[k] = inv;
    Scalar* col_k = m + n * k;
    for (int i = k + 1; i < n; ++i) col_k[i] = product(col_k[i], inv);
    for (int j = k + 1; j < n; ++j) {
      Scalar* col_j = m + n * j;
      const Scalar u = col_j[k];
      for (int i = k + 1; i < n; ++i) col_j[i] = minus_product(col_j[i], col_k[i], u);
    }
  }
  pivot_ratio_ = n > 0 ? std::sqrt(max_pivot / min_pivot) : 1.0;
  return true;
}

template <class Scalar>
void DenseLU<Scalar>::solve(Scalar* b) const {
  const int n = n_;
  const Scalar* m = lu_.data();
  for (int k = 0; k < n; ++k)
    if (pivot_[k] != k) std::swap(b[k], b[pivot_[k]]);
  for (int k = 0; k < n; ++k) {  // L y = P b, unit lower triangle
    const Scalar bk = b[k];
    const Scalar* col = m + n * k;
    for (int i = k + 1; i < n; ++i) b[i] = minus_product(b[i], col[i], bk);
  }
  for (int k = n - 1; k >= 0; --k) {  // U x = y
    b[k] = product(b[k], inv_diag_[k]);
    const Scalar bk = b[k];
    const Scalar* col = m + n * k;
    for (int i = 0; i < k; ++i) b[i] = minus_product(b[i], col[i], bk);
  }
}

template class DenseLU<std::complex<double>>;
template class DenseLU<ComplexDD>;

template <class Scalar>
double condition_number(DenseLU<Scalar>& lu, const Scalar* a, Scalar* column) {
  const int n = lu.size();
  double norm_a = 0;
  for (int k = 0; k < n; ++k) {
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += std::sqrt(abs2(a[i + n * k]));
    norm_a = std::max(norm_a, sum);
  }
  if (!lu.factor(a)) return std::numeric_limits<double>::infinity();
  double norm_inv = 0;
  for (int k = 0; k < n; ++k) {
    std::fill(column, column + n, Scalar(0.0));
    column[k] = Scalar(1.0);
    lu.solve(column);
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += std::sqrt(abs2(column[i]));
    norm_inv = std::max(norm_inv, sum);
  }
  return std::isfinite(norm_a * norm_inv) ? std::max(1.0, norm_a) * norm_inv : std::numeric_limits<double>::infinity();
}

template double condition_number(DenseLU<std::complex<double>>&, const std::complex<double>*, std::complex<double>*);
template double condition_number(DenseLU<ComplexDD>&, const ComplexDD*, ComplexDD*);

}  // namespace sixbar::homotopy
