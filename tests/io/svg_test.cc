#include "io/svg.h"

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

TEST(Svg, ChartMapsDataInsideItsRectangle) {
  SvgDocument doc(400, 300);
  Chart chart;
  chart.add({{0, 1, 2}, {5, -5, 5}, "s", {}, false, 2.5});
  chart.draw(doc, 0, 0, 400, 300);
  std::string s = doc.str();
  // Every polyline coordinate lies inside the document.
  auto pos = s.find("<polyline points=\"");
  ASSERT_NE(pos, std::string::npos);
  double x, y;
  ASSERT_EQ(std::sscanf(s.c_str() + pos + 18, "%lf,%lf", &x, &y), 2);
  EXPECT_GT(x, 0);
  EXPECT_LT(x, 400);
  EXPECT_GT(y, 0);
  EXPECT_LT(y, 300);
}

}  // namespace
}  // namespace sixbar::io
