#include "device/fabrication_outline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace sixbar::device {

namespace {

struct P {
  double x, y;
};

double degrees(double radians) { return radians * 180 / std::numbers::pi; }

// The outline of the convex hull of circles of radius r about the points, taken counter-clockwise: an
// offset line along each edge and an arc about each point between its two edge normals.
void rounded_hull(const std::vector<P>& points, double r, LinkOutline* out) {
  const std::size_t n = std::min<std::size_t>(points.size(), 3);
  std::array<P, 3> pts{};
  std::copy_n(points.begin(), n, pts.begin());
  if (n == 3) {
    const P a = pts[0], b = pts[1], c = pts[2];
    if ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) < 0) std::swap(pts[1], pts[2]);
  }
  std::vector<double> normal(n);  // outward normal angle of edge i -> i+1 (right of the direction)
  for (std::size_t i = 0; i < n; ++i) {
    const P& a = pts[i];
    const P& b = pts[(i + 1) % n];
    const double along = std::atan2(b.y - a.y, b.x - a.x);
    normal[i] = along - std::numbers::pi / 2;
    out->lines.push_back({a.x + r * std::cos(normal[i]), a.y + r * std::sin(normal[i]),
                          b.x + r * std::cos(normal[i]), b.y + r * std::sin(normal[i])});
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double from = normal[(i + n - 1) % n], to = normal[i];
    out->arcs.push_back({pts[i].x, pts[i].y, r, degrees(from), degrees(to)});
  }
}

}  // namespace

std::vector<LinkOutline> link_outlines(const GeneratorDimensions& g, const FabricationOptions& options) {
  const double r = options.bar_width * g.scale / 2, hole = options.hole_diameter * g.scale / 2;
  const std::pair<const char*, const char*> links[] = {{"GROUND_AB", "AB"}, {"CRANK_AC", "AC"},
                                                       {"OUTPUT_BDF", "BDF"}, {"COUPLER_CGH", "CGH"},
                                                       {"DYAD_DG", "DG"}, {"DYAD_FH", "FH"}};
  std::vector<LinkOutline> out;
  for (const auto& [layer, pivots] : links) {
    LinkOutline link;
    link.layer = layer;
    link.pivots = pivots;
    std::vector<P> pts;
    for (const char* c = pivots; *c; ++c) {
      const PivotPosition& p = g.pivot(*c);
      pts.push_back({p.x, p.y});
      link.holes.push_back({p.x, p.y, hole});
    }
    rounded_hull(pts, r, &link);
    out.push_back(std::move(link));
  }
  return out;
}

}  // namespace sixbar::device
