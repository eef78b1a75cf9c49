// Deflated Newton finds the other root of a near-double pair next to a known one, and nothing where the
// known root is alone.
#include "homotopy/deflated_newton.h"

#include <gtest/gtest.h>

#include "homotopy/bertini_parser.h"
#include "homotopy/polynomial_system.h"

namespace sixbar::homotopy {
namespace {

PolynomialSystem parse(const std::string& body) { return PolynomialSystem(parse_bertini("INPUT\n" + body, "test")); }

// (x - 1)(x - 1 - eps) = 0, y^2 = 2 + x: two roots 1e-6 apart in x, each of condition about 1e6.
TEST(DeflatedNewton, FindsTheOtherRootOfANearDoublePair) {
  const PolynomialSystem s = parse(
      "variable_group x, y;\nfunction f1, f2;\nf1 = (x - 1)*(x - 1.000001);\nf2 = y^2 - 2 - x;\nEND;\n");
  const std::vector<Complex> known = {1.0, std::sqrt(3.0)};
  const auto root = deflated_root_near(s, {}, {known});
  ASSERT_TRUE(root.has_value());
  EXPECT_NEAR(std::abs((*root)[0] - 1.000001), 0.0, 1e-12);
  EXPECT_NEAR(std::abs((*root)[1] - std::sqrt(3.000001)), 0.0, 1e-12);
  // With both known, anything it returns is one of the two roots at y = -sqrt(3 or 3.000001).
  const auto other = deflated_root_near(s, {}, {known, *root});
  if (other) {
    EXPECT_LT(std::abs((*other)[1] + std::sqrt(2.0 + (*other)[0])), 1e-9);
  }
}

// x^2 = 4, x y = 2 has exactly the roots (2, 1) and (-2, -1): with both known there is nothing to find,
// and with one known the only thing it may find is the other.
TEST(DeflatedNewton, ReturnsOnlyTrueRoots) {
  const PolynomialSystem s = parse("variable_group x, y;\nfunction f1, f2;\nf1 = x^2 - 4;\nf2 = x*y - 2;\nEND;\n");
  EXPECT_FALSE(deflated_root_near(s, {}, {{2.0, 1.0}, {-2.0, -1.0}}).has_value());
  const auto root = deflated_root_near(s, {}, {{2.0, 1.0}});
  if (root) {
    EXPECT_NEAR(std::abs((*root)[0] + 2.0), 0.0, 1e-14);
    EXPECT_NEAR(std::abs((*root)[1] + 1.0), 0.0, 1e-14);
  }
}

}  // namespace
}  // namespace sixbar::homotopy
