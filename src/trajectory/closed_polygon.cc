#include "trajectory/closed_polygon.h"

#include <cmath>

namespace sixbar::trajectory {

std::size_t edge_point_count_minus_one(double edge_length, double spacing) {
  // Start from the real-arithmetic answer ceil(L / dP) - 1 and correct it against the strict inequality
  // of paper eq. 3 as evaluated in floating point.
  double m = std::ceil(edge_length / spacing) - 1;
  if (m < 0) m = 0;
  while ((m + 1) * spacing < edge_length) m += 1;
  while (m > 0 && m * spacing >= edge_length) m -= 1;
  return static_cast<std::size_t>(m);
}

PolygonDiscretization discretize_closed_polygon(std::span<const Eigen::Vector3d> W, double spacing) {
  PolygonDiscretization out;
  const std::size_t N = W.size();
  if (N < 3) {
    out.status = PolygonStatus::kTooFewPoints;
    return out;
  }
  if (!(spacing > 0) || !std::isfinite(spacing)) {
    out.status = PolygonStatus::kNonPositiveSpacing;
    return out;
  }
  std::size_t n = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const double length = (W[(i + 1) % N] - W[i]).norm();
    if (!(length > 0)) {
      out.status = PolygonStatus::kDuplicatePoint;
      out.bad_vertex = i;
      return out;
    }
    if (length / spacing > static_cast<double>(kMaxPolygonPoints)) {
      out.status = PolygonStatus::kTooManyPoints;
      return out;
    }
    n += edge_point_count_minus_one(length, spacing) + 1;  // paper eq. 4
    if (n > kMaxPolygonPoints) {
      out.status = PolygonStatus::kTooManyPoints;
      return out;
    }
  }
  out.points.reserve(n);
  out.vertex_index.reserve(N);
  for (std::size_t i = 0; i < N; ++i) {
    const Eigen::Vector3d edge = W[(i + 1) % N] - W[i];
    const double length = edge.norm();
    const Eigen::Vector3d step = edge / length * spacing;
    const std::size_t l_i = edge_point_count_minus_one(length, spacing);
    out.vertex_index.push_back(out.points.size());
    for (std::size_t j = 0; j <= l_i; ++j) out.points.push_back(W[i] + step * static_cast<double>(j));  // eq. 3
  }
  return out;
}

}  // namespace sixbar::trajectory
