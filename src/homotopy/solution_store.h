#pragma once
// A growing set of points of C^n with deduplication by tolerance, fast at millions of points: points are
// bucketed by a fixed random real projection of their scaled coordinates, and a query compares only
// against the points of its own and the two neighbouring buckets.
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "homotopy/system.h"

namespace sixbar::homotopy {

class SolutionStore {
 public:
  // Two points are the same when max_k |x_k - y_k| <= tolerance * max(1, max_k |x_k|).
  explicit SolutionStore(int n, double tolerance = 1e-8);

  int dimension() const { return n_; }
  std::size_t size() const { return points_.size() / static_cast<std::size_t>(n_); }
  const Complex* operator[](std::size_t i) const { return points_.data() + i * static_cast<std::size_t>(n_); }
  const std::vector<Complex>& data() const { return points_; }

  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  // Index of a stored point equal to x, or npos.
  std::size_t find(const Complex* x) const;
  // Inserts x unless an equal point is stored; returns {index, inserted}.
  std::pair<std::size_t, bool> insert(const Complex* x);

  void reserve(std::size_t count);

  // The store's equality of two points of C^n: max_k |a_k - b_k| <= tolerance max(scale(a), scale(b)),
  // with scale(x) = max(1, |x|_inf).
  static bool equal(const Complex* a, const Complex* b, int n, double tolerance);
  static double scale(const Complex* x, int n);

 private:
  std::int64_t bucket(const Complex* x) const;
  bool same(const Complex* a, const Complex* b) const;

  int n_;
  double tolerance_;
  double cell_;
  std::vector<Complex> weights_;
  std::vector<Complex> points_;
  std::unordered_multimap<std::int64_t, std::uint32_t> buckets_;
};

}  // namespace sixbar::homotopy
