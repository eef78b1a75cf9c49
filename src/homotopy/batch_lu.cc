#include "homotopy/batch_lu.h"

#include <cmath>

#include "homotopy/fused.h"

namespace sixbar::homotopy {
namespace {

using Vector = ComplexLanes<BatchLU::kLanes>::Vector;
typedef long long Mask __attribute__((vector_size(32)));  // a lane comparison's result: 0 or -1

Vector select(Mask m, Vector a, Vector b) { return m ? a : b; }

}  // namespace

BatchLU::BatchLU(int n) : n_(n), lu_(static_cast<std::size_t>(n) * n), inv_diag_(n) {
  for (auto& p : pivot_) p.assign(n, 0);
}

void BatchLU::load(int lane, const std::complex<double>* a) {
  const std::size_t size = static_cast<std::size_t>(n_) * n_;
  for (std::size_t k = 0; k < size; ++k) {
    lu_[k].re[lane] = a[k].real();
    lu_[k].im[lane] = a[k].imag();
  }
}

unsigned BatchLU::factor(unsigned lanes) {
  const int n = n_;
  for (int l = 0; l < kLanes; ++l) {
    if (lanes & (1u << l)) continue;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) lu_[i + n * j].set_lane(l, i == j ? 1.0 : 0.0);
  }
  Lanes* m = lu_.data();
  Mask good = Mask{} - 1;
  for (int k = 0; k < n; ++k) {
    // Partial pivoting lane by lane: the largest |entry|^2 of column k at or below the diagonal, the
    // first of equals (DenseLU's strict comparison).
    Vector best = fused::abs2(m[k + n * k]);
    Mask p = Mask{} + k;
    for (int i = k + 1; i < n; ++i) {
      const Vector v = fused::abs2(m[i + n * k]);
      const Mask greater = v > best;
      best = greater ? v : best;
      p = greater ? Mask{} + i : p;
    }
    for (int l = 0; l < kLanes; ++l) {
      pivot_[l][k] = static_cast<int>(p[l]);
      if (!(best[l] > 0) || !std::isfinite(best[l])) good[l] = 0;
    }
    for (int i = k + 1; i < n; ++i) {
      const Mask swap = p == i;
      if (!(swap[0] | swap[1] | swap[2] | swap[3])) continue;
      for (int j = 0; j < n; ++j) {
        Lanes& a = m[k + n * j];
        Lanes& b = m[i + n * j];
        const Lanes ak = a;
        a.re = select(swap, b.re, a.re);
        a.im = select(swap, b.im, a.im);
        b.re = select(swap, ak.re, b.re);
        b.im = select(swap, ak.im, b.im);
      }
    }
    const Lanes inv = fused::reciprocal(m[k + n * k]);
    inv_diag_[k] = inv;
    Lanes* col_k = m + n * k;
    for (int i = k + 1; i < n; ++i) col_k[i] = fused::mul(col_k[i], inv);
    for (int j = k + 1; j < n; ++j) {
      Lanes* col_j = m + n * j;
      const Lanes u = col_j[k];
      for (int i = k + 1; i < n; ++i) col_j[i] = fused::mul_sub(col_j[i], col_k[i], u);
    }
  }
  unsigned ok = 0;
  for (int l = 0; l < kLanes; ++l)
    if ((lanes & (1u << l)) && good[l]) ok |= 1u << l;
  return ok;
}

void BatchLU::solve(Lanes* b) const {
  const int n = n_;
  const Lanes* m = lu_.data();
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < kLanes; ++l) {
      const int p = pivot_[l][k];
      if (p == k) continue;
      // By value: clang binds no reference to a vector-extension element (the fuzz build, docs/robustness.md).
      const double re = b[k].re[l], im = b[k].im[l];
      b[k].re[l] = b[p].re[l];
      b[k].im[l] = b[p].im[l];
      b[p].re[l] = re;
      b[p].im[l] = im;
    }
  for (int k = 0; k < n; ++k) {  // L y = P b, unit lower triangle
    const Lanes bk = b[k];
    const Lanes* col = m + n * k;
    for (int i = k + 1; i < n; ++i) b[i] = fused::mul_sub(b[i], col[i], bk);
  }
  for (int k = n - 1; k >= 0; --k) {  // U x = y
    b[k] = fused::mul(b[k], inv_diag_[k]);
    const Lanes bk = b[k];
    const Lanes* col = m + n * k;
    for (int i = 0; i < k; ++i) b[i] = fused::mul_sub(b[i], col[i], bk);
  }
}

}  // namespace sixbar::homotopy
