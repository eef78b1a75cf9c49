#include "device/fabrication_outline.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "device_test_support.h"

namespace sixbar::device {
namespace {

struct Pt {
  double x, y;
};
Pt arc_point(const OutlineArc& a, double degrees) {
  const double t = degrees * std::numbers::pi / 180;
  return {a.cx + a.radius * std::cos(t), a.cy + a.radius * std::sin(t)};
}
double gap(Pt a, Pt b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Every plate's outline is one closed curve: each edge line starts where the previous arc ends and ends
// where the next arc starts, every arc turns counter-clockwise by less than a full turn, and the holes sit
// on the pivots at the arcs' centres.
TEST(FabricationOutline, EveryPlateIsAClosedRoundedOutlineAroundItsPivots) {
  std::array<GeneratorDesign, 4> designs;
  for (Joint j : trajectory::kJoints) designs[std::size_t(j)] = testing::planted_generator(j).design;
  PackagingOptions o;
  o.min_transmission = 0;
  const Packaging p = package_device(testing::magpie_chain_motion(), designs, o);
  const DimensionTable table = dimension_table(p.device, p.checks);
  for (const GeneratorDimensions& g : table.generators) {
    const std::vector<LinkOutline> links = link_outlines(g);
    ASSERT_EQ(links.size(), 6u);
    for (const LinkOutline& link : links) {
      const std::size_t n = link.pivots.size();
      ASSERT_EQ(link.lines.size(), n) << link.layer;
      ASSERT_EQ(link.arcs.size(), n) << link.layer;
      ASSERT_EQ(link.holes.size(), n) << link.layer;
      for (std::size_t i = 0; i < n; ++i) {
        const OutlineLine& line = link.lines[i];
        const OutlineArc& from = link.arcs[i];
        const OutlineArc& to = link.arcs[(i + 1) % n];
        EXPECT_LT(gap({line.x1, line.y1}, arc_point(from, from.end_degrees)), 1e-12) << link.layer;
        EXPECT_LT(gap({line.x2, line.y2}, arc_point(to, to.start_degrees)), 1e-12) << link.layer;
        const double sweep = std::remainder(from.end_degrees - from.start_degrees - 180, 360) + 180;
        EXPECT_GT(sweep, 0) << link.layer;
        EXPECT_LT(sweep, 360) << link.layer;
        EXPECT_LT(link.holes[i].radius, from.radius);
      }
      for (const OutlineCircle& hole : link.holes) {
        bool on_pivot = false;
        for (char c : link.pivots) on_pivot |= gap({hole.cx, hole.cy}, {g.pivot(c).x, g.pivot(c).y}) < 1e-15;
        EXPECT_TRUE(on_pivot) << link.layer;
      }
    }
  }
}

}  // namespace
}  // namespace sixbar::device
