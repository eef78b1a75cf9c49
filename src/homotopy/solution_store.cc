#include "homotopy/solution_store.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace sixbar::homotopy {
double SolutionStore::scale(const Complex* x, int n) {
  double s2 = 1.0;
  for (int k = 0; k < n; ++k) s2 = std::max(s2, std::norm(x[k]));
  return std::sqrt(s2);
}

SolutionStore::SolutionStore(int n, double tolerance) : n_(n), tolerance_(tolerance), weights_(n) {
  std::mt19937_64 rng(0x5eedb0a7);
  std::normal_distribution<double> g;
  double total = 0;
  for (auto& w : weights_) {
    w = {g(rng), g(rng)};
    total += std::abs(w);
  }
  // Equal points differ by at most 2 * tolerance per scaled coordinate, so by 2 * tolerance * total in the
  // projection: a cell twice that wide keeps every equal pair within neighbouring cells.
  cell_ = 4.0 * tolerance_ * std::max(total, 1.0);
}

std::int64_t SolutionStore::bucket(const Complex* x) const {
  double s = scale(x, n_);
  double proj = 0;
  for (int k = 0; k < n_; ++k) proj += (weights_[k] * x[k]).real();
  return static_cast<std::int64_t>(std::floor(proj / s / cell_));
}

bool SolutionStore::equal(const Complex* a, const Complex* b, int n, double tolerance) {
  const double tol = tolerance * std::max(scale(a, n), scale(b, n));
  const double tol2 = tol * tol;
  for (int k = 0; k < n; ++k)
    if (!(std::norm(a[k] - b[k]) <= tol2)) return false;
  return true;
}

bool SolutionStore::same(const Complex* a, const Complex* b) const { return equal(a, b, n_, tolerance_); }

std::size_t SolutionStore::find(const Complex* x) const {
  if (!std::isfinite(x[0].real())) return npos;
  std::int64_t key = bucket(x);
  for (std::int64_t k = key - 1; k <= key + 1; ++k) {
    auto [lo, hi] = buckets_.equal_range(k);
    for (auto it = lo; it != hi; ++it)
      if (same(x, (*this)[it->second])) return it->second;
  }
  return npos;
}

std::pair<std::size_t, bool> SolutionStore::insert(const Complex* x) {
  std::size_t found = find(x);
  if (found != npos) return {found, false};
  std::size_t index = size();
  points_.insert(points_.end(), x, x + n_);
  buckets_.emplace(bucket(x), static_cast<std::uint32_t>(index));
  return {index, true};
}

void SolutionStore::reserve(std::size_t count) {
  points_.reserve(count * static_cast<std::size_t>(n_));
  buckets_.reserve(count);
}

}  // namespace sixbar::homotopy
