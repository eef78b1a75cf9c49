#include "homotopy/dd_lanes.h"

#include <cmath>

#include <random>

#include <gtest/gtest.h>

#include "homotopy/scalar.h"

namespace sixbar::homotopy {
namespace {

// A double-double number with a full low part.
DD random_dd(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  const double hi = g(rng) * std::exp2(static_cast<double>(static_cast<int>(rng() % 40) - 20));
  return DD(hi) + DD(hi * 1e-17 * g(rng));
}

// Each lane computes what DD computes, to double-double accuracy: products and quotients within an ulp of
// the low part, sums (the cheaper form) within 2^-104 of the operands' size.
TEST(DDLanes, EveryLaneIsTheScalarDoubleDouble) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    DD a[4], b[4];
    DDLanes la, lb;
    for (int k = 0; k < 4; ++k) {
      a[k] = random_dd(rng);
      b[k] = random_dd(rng);
    }
    la = DDLanes(DDLanes::Vector{a[0].hi, a[1].hi, a[2].hi, a[3].hi}, DDLanes::Vector{a[0].lo, a[1].lo, a[2].lo, a[3].lo});
    lb = DDLanes(DDLanes::Vector{b[0].hi, b[1].hi, b[2].hi, b[3].hi}, DDLanes::Vector{b[0].lo, b[1].lo, b[2].lo, b[3].lo});
    const DDLanes sum = la + lb, difference = la - lb, product = la * lb, quotient = la / lb;
    for (int k = 0; k < 4; ++k) {
      const DD size = DD(std::abs(a[k].hi)) + DD(std::abs(b[k].hi));
      const DD sum_error = sum.lane(k) - (a[k] + b[k]), difference_error = difference.lane(k) - (a[k] - b[k]);
      EXPECT_LE(std::abs(sum_error.hi), 1e-31 * size.hi) << trial << " " << k;
      EXPECT_LE(std::abs(difference_error.hi), 1e-31 * size.hi) << trial << " " << k;
      // Products and quotients within an ulp of the low part (the compiler may contract a low-part sum).
      EXPECT_EQ(product.lane(k).hi, (a[k] * b[k]).hi);
      EXPECT_NEAR(product.lane(k).lo, (a[k] * b[k]).lo, 1e-31 * std::abs((a[k] * b[k]).hi));
      EXPECT_EQ(quotient.lane(k).hi, (a[k] / b[k]).hi);
      EXPECT_NEAR(quotient.lane(k).lo, (a[k] / b[k]).lo, 1e-31 * std::abs((a[k] / b[k]).hi));
    }
  }
}

TEST(ComplexDDLanes, ProductsAndReciprocalsMatchComplexDD) {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 100; ++trial) {
    ComplexDD a[4], b[4];
    for (int k = 0; k < 4; ++k) {
      a[k] = ComplexDD(random_dd(rng), random_dd(rng));
      b[k] = ComplexDD(random_dd(rng), random_dd(rng));
    }
    const ComplexDDLanes la = make_lanes(a[0], a[1], a[2], a[3]), lb = make_lanes(b[0], b[1], b[2], b[3]);
    const ComplexDDLanes product = la * lb, inverse = reciprocal(lb);
    for (int k = 0; k < 4; ++k) {
      EXPECT_TRUE(la.lane(k) == a[k]);
      const ComplexDD p = a[k] * b[k], q = ComplexDD(1.0) / b[k];
      const ComplexDD dp = product.lane(k) - p, dq = inverse.lane(k) - q;
      EXPECT_LE(std::sqrt(abs2(dp)), 1e-30 * std::sqrt(abs2(p))) << trial << " " << k;
      EXPECT_LE(std::sqrt(abs2(dq)), 1e-30 * std::sqrt(abs2(q))) << trial << " " << k;
      // And they are double-double accurate: the residual of the reciprocal is at double-double level.
      const ComplexDD one = inverse.lane(k) * b[k] - ComplexDD(1.0);
      EXPECT_LE(std::sqrt(abs2(one)), 1e-30);
    }
  }
}

}  // namespace
}  // namespace sixbar::homotopy
