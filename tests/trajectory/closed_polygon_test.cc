#include "trajectory/closed_polygon.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace sixbar::trajectory {
namespace {

TEST(ClosedPolygon, EdgeCountUsesTheStrictInequalityOfEq3) {
  // l_i = max{m : dP m < L}: an edge that is an exact multiple of dP does not repeat its end point.
  EXPECT_EQ(edge_point_count_minus_one(1.0, 0.25), 3u);
  EXPECT_EQ(edge_point_count_minus_one(1.01, 0.25), 4u);
  EXPECT_EQ(edge_point_count_minus_one(0.1, 0.25), 0u);
  EXPECT_EQ(edge_point_count_minus_one(0.3, 0.1), 2u);  // 0.3 / 0.1 rounds to 2.9999999999999996
}

TEST(ClosedPolygon, PointsLieOnTheEdgesSpacedByDeltaP) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-3, 3), spacing(0.01, 0.3);
  for (int s = 0; s < 50; ++s) {
    std::vector<Eigen::Vector3d> W(3 + s % 6);
    for (auto& w : W) w = {u(rng), u(rng), u(rng)};
    const double dP = spacing(rng);
    const PolygonDiscretization d = discretize_closed_polygon(W, dP);
    ASSERT_TRUE(d.is_success());
    ASSERT_EQ(d.vertex_index.size(), W.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < W.size(); ++i) {
      const Eigen::Vector3d next = W[(i + 1) % W.size()];
      const double L = (next - W[i]).norm();
      const std::size_t l_i = static_cast<std::size_t>(std::ceil(L / dP)) - 1;
      EXPECT_EQ(d.vertex_index[i], n);
      EXPECT_EQ(d.points[n], W[i]);
      for (std::size_t j = 0; j <= l_i; ++j) {
        const Eigen::Vector3d& P = d.points[n + j];
        EXPECT_NEAR((P - W[i]).norm(), dP * static_cast<double>(j), 1e-12);   // spaced by dP from W_i
        EXPECT_NEAR((P - W[i]).norm() + (next - P).norm(), L, 1e-12);        // on the segment
      }
      EXPECT_LT(dP * static_cast<double>(l_i), L);
      EXPECT_GE(dP * static_cast<double>(l_i + 1), L - 1e-12);
      n += l_i + 1;  // paper eq. 4
    }
    EXPECT_EQ(d.points.size(), n);
  }
}

TEST(ClosedPolygon, TooFewPointsAreRefused) {
  std::vector<Eigen::Vector3d> W = {{1, 0, 0}, {2, 0, 0}};
  EXPECT_EQ(discretize_closed_polygon(W, 0.1).status, PolygonStatus::kTooFewPoints);
}

TEST(ClosedPolygon, ConsecutiveDuplicatesAreRefusedAndNamed) {
  std::vector<Eigen::Vector3d> W = {{1, 0, 0}, {2, 0, 0}, {2, 0, 0}, {1, 1, 0}};
  const PolygonDiscretization d = discretize_closed_polygon(W, 0.1);
  EXPECT_EQ(d.status, PolygonStatus::kDuplicatePoint);
  EXPECT_EQ(d.bad_vertex, 1u);
  // The closing edge W_N -> W_1 counts too.
  W = {{1, 0, 0}, {2, 0, 0}, {1, 1, 0}, {1, 0, 0}};
  EXPECT_EQ(discretize_closed_polygon(W, 0.1).bad_vertex, 3u);
}

TEST(ClosedPolygon, NonPositiveOrTinySpacingIsRefused) {
  std::vector<Eigen::Vector3d> W = {{1, 0, 0}, {2, 0, 0}, {1, 1, 0}};
  EXPECT_EQ(discretize_closed_polygon(W, 0).status, PolygonStatus::kNonPositiveSpacing);
  EXPECT_EQ(discretize_closed_polygon(W, -0.1).status, PolygonStatus::kNonPositiveSpacing);
  EXPECT_EQ(discretize_closed_polygon(W, std::nan("")).status, PolygonStatus::kNonPositiveSpacing);
  EXPECT_EQ(discretize_closed_polygon(W, 1e-9).status, PolygonStatus::kTooManyPoints);
}

}  // namespace
}  // namespace sixbar::trajectory
