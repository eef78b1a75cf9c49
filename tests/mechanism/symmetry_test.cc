#include "mechanism/symmetry.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "mechanism/function_analysis.h"
#include "mechanism/synthesis_system.h"
#include "test_support.h"

namespace sixbar::mechanism {
namespace {

double distance(const Unknowns& a, const Unknowns& b) {
  double d = 0;
  for (int k = 0; k < 10; ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

int index_in(const Orbit& members, const Unknowns& y) {
  for (int m = 0; m < 6; ++m)
    if (distance(members[m], y) < 1e-9 * (1 + distance(y, Unknowns{}))) return m;
  return -1;
}

TEST(Symmetry, EachMapKeepsGenericComplexSolutions) {
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const auto s = testing::generic_solution(rng);
    ASSERT_LT(relative_residual(s.x, s.p), 1e-11);
    for (const Unknowns& y : {sigma(s.x), kappa1(s.x), kappa2(s.x)}) {
      EXPECT_LT(relative_residual(y, s.p), 1e-9);
      EXPECT_GT(distance(y, s.x), 1e-3);  // the action is free: no fixed points
    }
  }
}

TEST(Symmetry, EachMapKeepsPhysicalLinkages) {
  std::mt19937_64 rng(32);
  const auto planted = plant_task(rng);
  ASSERT_TRUE(planted.has_value());
  const Parameters p = task_parameters(planted->tasks);
  const Orbit members = orbit(planted->linkage.unknowns());
  for (const Unknowns& y : members) {
    EXPECT_LT(relative_residual(y, p), 1e-10);
    EXPECT_TRUE(is_physical(y, 1e-12));  // the maps send physical linkages to physical linkages
  }
}

TEST(Symmetry, GroupHasOrderSixAndOrbitIsClosed) {
  std::mt19937_64 rng(33);
  for (int trial = 0; trial < 10; ++trial) {
    Unknowns x;
    for (auto& v : x) v = testing::random_complex(rng);
    const Orbit members = orbit(x);
    // Six distinct members.
    for (int a = 0; a < 6; ++a)
      for (int b = a + 1; b < 6; ++b) EXPECT_GT(distance(members[a], members[b]), 1e-6);
    // Every generator maps the orbit onto itself, as a permutation.
    for (auto map : {&sigma, &kappa1, &kappa2}) {
      std::vector<bool> hit(6, false);
      for (int m = 0; m < 6; ++m) {
        const int i = index_in(members, (*map)(members[m]));
        ASSERT_GE(i, 0);
        hit[std::size_t(i)] = true;
      }
      for (bool h : hit) EXPECT_TRUE(h);
    }
    // The generators are involutions and the group is not abelian (S3, not Z6).
    EXPECT_LT(distance(sigma(sigma(x)), x), 1e-12);
    EXPECT_LT(distance(kappa1(kappa1(x)), x), 1e-9);
    EXPECT_LT(distance(kappa2(kappa2(x)), x), 1e-9);
    EXPECT_GT(distance(sigma(kappa1(x)), kappa1(sigma(x))), 1e-6);
  }
}

TEST(Symmetry, CanonicalRepresentativeIsSharedAndStable) {
  std::mt19937_64 rng(34);
  for (int trial = 0; trial < 20; ++trial) {
    Unknowns x;
    for (auto& v : x) v = testing::random_complex(rng);
    const Unknowns c = canonical(x);
    for (const Unknowns& y : orbit(x)) {
      EXPECT_LT(distance(canonical(y), c), 1e-9);
      Unknowns perturbed = y;
      for (auto& v : perturbed) v += testing::random_complex(rng, 1e-11);
      EXPECT_LT(distance(canonical(perturbed), c), 1e-8);
    }
  }
}

TEST(Symmetry, GroupActionInterfaceMatchesOrbit) {
  std::mt19937_64 rng(35);
  Unknowns x;
  for (auto& v : x) v = testing::random_complex(rng);
  StephensonGroupAction action;
  std::array<Complex, 60> out;
  ASSERT_TRUE(action.orbit(x.data(), out.data()));
  const Orbit members = orbit(x);
  for (int m = 0; m < 6; ++m)
    for (int k = 0; k < 10; ++k) EXPECT_EQ(out[std::size_t(10 * m + k)], members[m][k]);
  x[kH] = x[kG];
  EXPECT_FALSE(action.orbit(x.data(), out.data()));
}

// Cognates generate the same input-output function over a full crank turn (Roberts-Chebyshev).
TEST(Symmetry, CognatesKeepTheInputOutputFunction) {
  std::mt19937_64 rng(36);
  const auto planted = plant_task(rng);
  ASSERT_TRUE(planted.has_value());
  const auto triple = cognates(planted->linkage);
  const auto psi = output_function(planted->linkage, planted->analysis);
  for (int c = 1; c < 3; ++c) {
    ASSERT_EQ(degeneracy(triple[c]), "");
    const FunctionAnalysis a = analyze_function_generator(triple[c]);
    ASSERT_TRUE(a.crank_fully_rotates);
    EXPECT_EQ(a.turn.branches.size(), planted->analysis.turn.branches.size());
    const auto psi_c = output_function(triple[c], a);
    for (int k = 0; k < 64; ++k) {
      const double phi = 2 * 3.141592653589793 * (k + 0.37) / 64;
      EXPECT_NEAR(wrap_angle(psi_c(phi) - psi(phi)), 0, 1e-9) << "cognate " << c << " phi " << phi;
    }
  }
}

}  // namespace
}  // namespace sixbar::mechanism
