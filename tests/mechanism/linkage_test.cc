#include "mechanism/linkage.h"

#include <random>

#include <gtest/gtest.h>

#include "test_support.h"

namespace sixbar::mechanism {
namespace {

TEST(Linkage, NormalizeInvertsPlace) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Linkage l = random_linkage(rng);
    const Placement map{testing::random_complex(rng, 3.0), testing::random_complex(rng, 3.0)};
    Placement back;
    const Linkage again = normalize(place(l, map), &back);
    EXPECT_NEAR(std::abs(again.C - l.C), 0, 1e-12);
    EXPECT_NEAR(std::abs(again.H - l.H), 0, 1e-12);
    EXPECT_NEAR(std::abs(back.A - map.A), 0, 0);
    // A similarity scales every length by |B - A|.
    const double scale = std::abs(map.B - map.A);
    const PlacedLinkage placed = place(l, map);
    EXPECT_NEAR(std::abs(placed.G - placed.D), scale * link_lengths(l).dyad_DG, 1e-12 * scale);
  }
}

TEST(Linkage, PhysicalTest) {
  std::mt19937_64 rng(12);
  const Linkage l = random_linkage(rng);
  Unknowns x = l.unknowns();
  EXPECT_TRUE(is_physical(x));
  x[7] += 1e-6;
  EXPECT_FALSE(is_physical(x, 1e-8));
  EXPECT_TRUE(is_physical(x, 1e-5));
  const Linkage back = linkage_from_unknowns(l.unknowns());
  EXPECT_EQ(back.F, l.F);
}

TEST(Linkage, DegeneracyNamesTheLink) {
  Linkage l{{0.3, 0.2}, {1.2, 0.8}, {1.6, 0.1}, {0.9, 1.4}, {1.5, 1.2}};
  EXPECT_EQ(degeneracy(l), "");
  Linkage zero_crank = l;
  zero_crank.C = 0;
  EXPECT_NE(degeneracy(zero_crank).find("crank AC"), std::string::npos);
  Linkage dyad = l;
  dyad.G = dyad.D;
  EXPECT_NE(degeneracy(dyad).find("link DG"), std::string::npos);
  Linkage collinear = l;
  collinear.F = 1.0 + 2.0 * (l.D - 1.0);
  EXPECT_NE(degeneracy(collinear).find("link BDF is collinear"), std::string::npos);
  Linkage coupler = l;
  coupler.H = l.C + 0.5 * (l.G - l.C);
  EXPECT_NE(degeneracy(coupler).find("link CGH is collinear"), std::string::npos);
  Linkage nan = l;
  nan.D = Complex(std::nan(""), 0);
  EXPECT_NE(degeneracy(nan).find("joint D"), std::string::npos);
}

TEST(Linkage, MovedKeepsLinkLengths) {
  std::mt19937_64 rng(13);
  const Linkage l = random_linkage(rng);
  const Complex Q = std::polar(1.0, 0.7), R = std::polar(1.0, -0.4), S = std::polar(1.0, 1.9);
  const Linkage m = moved(l, Q, R, S);
  const LinkLengths a = link_lengths(l), b = link_lengths(m);
  EXPECT_NEAR(a.crank_AC, b.crank_AC, 1e-14);
  EXPECT_NEAR(a.output_DF, b.output_DF, 1e-14);
  EXPECT_NEAR(a.coupler_GH, b.coupler_GH, 1e-14);
  EXPECT_GE(a.ratio(), 1.0);
}

}  // namespace
}  // namespace sixbar::mechanism
