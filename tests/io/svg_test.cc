#include "io/svg.h"

#include <algorithm>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

namespace sixbar::io {
namespace {

TEST(Svg, DocumentIsWellFormedAndEscapesText) {
  SvgDocument doc(100, 50);
  doc.text({1, 2}, "a < b & c");
  doc.line({0, 0}, {10, 10}, {});
  std::string s = doc.str();
  EXPECT_EQ(s.rfind("<?xml", 0), 0u);
  EXPECT_NE(s.find("a &lt; b &amp; c"), std::string::npos);
  EXPECT_NE(s.find("</svg>"), std::string::npos);
}

// The coordinates of every `<TAG points="...">` element of an SVG text, one vector per element.
std::vector<std::vector<Point2>> point_lists(const std::string& svg, const std::string& tag) {
  std::vector<std::vector<Point2>> lists;
  const std::string key = "<" + tag + " points=\"";
  for (auto pos = svg.find(key); pos != std::string::npos; pos = svg.find(key, pos + 1)) {
    std::istringstream in(svg.substr(pos + key.size(), svg.find('"', pos + key.size()) - pos - key.size()));
    std::vector<Point2> points;
    for (Point2 p; in >> p.x && in.get() == ',' && in >> p.y;) points.push_back(p);
    lists.push_back(points);
  }
  return lists;
}

// Every data point lands inside the chart's frame, and the map is affine and keeps the axes' senses:
// equally spaced x stay equally spaced, equal y stay equal, larger y is higher on the page.
TEST(Svg, ChartMapsDataInsideItsRectangle) {
  SvgDocument doc(400, 300);
  Chart chart;
  chart.add({{0, 1, 2, 3}, {5, -5, 5, 0}, "s", {}, false, 2.5});
  chart.draw(doc, 0, 0, 400, 300);
  const std::string s = doc.str();
  const auto frames = point_lists(s, "polygon");
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].size(), 4u);
  double left = 1e300, right = -1e300, top = 1e300, bottom = -1e300;
  for (const Point2& p : frames[0])
    left = std::min(left, p.x), right = std::max(right, p.x), top = std::min(top, p.y), bottom = std::max(bottom, p.y);
  EXPECT_GT(left, 0);
  EXPECT_LT(right, 400);
  EXPECT_GT(top, 0);
  EXPECT_LT(bottom, 300);
  const auto lines = point_lists(s, "polyline");
  ASSERT_EQ(lines.size(), 1u);
  const std::vector<Point2>& p = lines[0];
  ASSERT_EQ(p.size(), 4u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GT(p[i].x, left) << "point " << i;
    EXPECT_LT(p[i].x, right) << "point " << i;
    EXPECT_GT(p[i].y, top) << "point " << i;
    EXPECT_LT(p[i].y, bottom) << "point " << i;
  }
  const double tolerance = 0.03;  // coordinates are written with two decimals
  for (std::size_t i = 1; i < p.size(); ++i) EXPECT_NEAR(p[i].x - p[i - 1].x, p[1].x - p[0].x, tolerance);
  EXPECT_GT(p[1].x, p[0].x);
  EXPECT_NEAR(p[0].y, p[2].y, tolerance);
  EXPECT_NEAR(p[3].y, 0.5 * (p[0].y + p[1].y), tolerance);
  EXPECT_LT(p[0].y, p[1].y);  // y = 5 is above y = -5
}

}  // namespace
}  // namespace sixbar::io
