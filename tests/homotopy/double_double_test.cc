#include "homotopy/double_double.h"

#include <random>

#include <gtest/gtest.h>

namespace sixbar::homotopy {
namespace {

TEST(DoubleDouble, OneThirdTimesThreeIsOneToThirtyDigits) {
  DD third = DD(1.0) / DD(3.0);
  DD err = third * DD(3.0) - DD(1.0);
  EXPECT_LT(std::abs(err.hi), 1e-31);
  EXPECT_GT(std::abs(third.lo), 0.0);  // more than a double holds
}

TEST(DoubleDouble, SqrtSquaresBack) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(1e-3, 1e3);
  for (int i = 0; i < 1000; ++i) {
    DD a = DD(u(rng)) / DD(u(rng));
    DD r = sqrt(a);
    EXPECT_LT(std::abs(double(r * r - a)), 1e-30 * a.hi);
  }
}

TEST(DoubleDouble, FieldIdentitiesHoldToDoubleDoubleAccuracy) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  for (int i = 0; i < 1000; ++i) {
    ComplexDD a(DD(g(rng)) / DD(3.0), DD(g(rng)));
    ComplexDD b(DD(g(rng)), DD(g(rng)) / DD(7.0));
    ComplexDD c = (a * b) / b - a;
    EXPECT_LT(double(abs(c)), 1e-29 * (1 + double(abs(a))));
    ComplexDD d = (a + b) - b - a;
    EXPECT_LT(double(abs(d)), 1e-30 * (1 + double(abs(a)) + double(abs(b))));
  }
}

TEST(DoubleDouble, DecimalRoundTrip) {
  DD x = parse_dd("3.14159265358979323846264338327950");
  EXPECT_EQ(to_string(x, 32).substr(0, 33), "3.1415926535897932384626433832795");
  DD pi_hi = 3.141592653589793116;
  EXPECT_NEAR(double(x - pi_hi), 1.2246467991473532e-16, 1e-30);
  EXPECT_EQ(to_string(parse_dd("-2.5e-3"), 5), "-2.5000e-03");
  EXPECT_THROW(parse_dd("1.2.3"), std::invalid_argument);
  EXPECT_THROW(parse_dd("e5"), std::invalid_argument);
}

}  // namespace
}  // namespace sixbar::homotopy
