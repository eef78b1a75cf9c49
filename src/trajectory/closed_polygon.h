#pragma once
// Discretization of a closed polygon W_1 .. W_N (W_{N+1} = W_1) into points spaced Delta P apart along
// each edge (paper eq. 3-4).
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace sixbar::trajectory {

enum class PolygonStatus {
  kSuccess,
  kTooFewPoints,        // fewer than 3 vertices
  kNonPositiveSpacing,  // Delta P <= 0 or not finite
  kDuplicatePoint,      // W_{i+1} = W_i: a zero-length edge, eq. 3 divides by |W_{i+1} - W_i| = 0
  kTooManyPoints,       // Delta P so small that n would exceed kMaxPolygonPoints
};

inline constexpr std::size_t kMaxPolygonPoints = 10'000'000;

struct PolygonDiscretization {
  PolygonStatus status = PolygonStatus::kSuccess;
  std::size_t bad_vertex = 0;             // kDuplicatePoint: the 0-based i with W_{i+1} = W_i
  std::vector<Eigen::Vector3d> points;    // P_k, k = 1..n, stored 0-based
  std::vector<std::size_t> vertex_index;  // the 0-based k with P_k = W_i, one per vertex

  bool is_success() const { return status == PolygonStatus::kSuccess; }
};

// l_i = max{m in Z : Delta P m < |W_{i+1} - W_i|} of paper eq. 3.
std::size_t edge_point_count_minus_one(double edge_length, double spacing);

// P_{i,j} = W_i + (W_{i+1} - W_i) / |W_{i+1} - W_i| Delta P j, j = 0..l_i (paper eq. 3), flattened in
// order into P_k, n = sum (l_i + 1) (paper eq. 4). P_n lies before W_1: the circuit is not repeated.
PolygonDiscretization discretize_closed_polygon(std::span<const Eigen::Vector3d> W, double spacing);

}  // namespace sixbar::trajectory
