#include "mechanism/synthesis_system.h"

#include <random>

#include <gtest/gtest.h>

#include "mechanism/newton.h"
#include "mechanism/symmetry.h"
#include "test_support.h"

namespace sixbar::mechanism {
namespace {

using homotopy::ComplexDD;
using homotopy::DD;

TEST(SynthesisSystem, Shape) {
  SynthesisSystem system;
  EXPECT_EQ(system.num_variables(), 10);
  EXPECT_EQ(system.num_parameters(), 40);
  EXPECT_EQ(system.degrees(), std::vector<int>(10, 8));
}

// E_j = N Nb - Delta^2 is R_j Rb_j = 1 times Delta^2: on a true linkage in a true configuration it
// vanishes (the check that the paper's eq. 40 fails, docs/equations.md §2).
TEST(SynthesisSystem, VanishesOnLinkageInItsOwnPositions) {
  std::mt19937_64 rng(21);
  const Linkage l = random_linkage(rng);
  const auto planted = plant_task(rng);
  ASSERT_TRUE(planted.has_value());
  const Parameters p = task_parameters(planted->tasks);
  EXPECT_LT(relative_residual(planted->linkage.unknowns(), p), 1e-11);
  // A different linkage does not solve that task.
  EXPECT_GT(relative_residual(l.unknowns(), p), 1e-3);
}

TEST(SynthesisSystem, JacobiansMatchCentralDifferences) {
  std::mt19937_64 rng(22);
  SynthesisSystem system;
  for (int trial = 0; trial < 5; ++trial) {
    const auto s = testing::generic_solution(rng);
    Unknowns x = s.x;
    for (auto& v : x) v += testing::random_complex(rng, 0.1);  // away from the solution
    std::array<Complex, 10> f;
    std::array<Complex, 100> jx;
    std::array<Complex, 400> jp;
    system.evaluate(x.data(), s.p.data(), f.data(), jx.data(), jp.data());
    const double h = 1e-6;
    for (int k = 0; k < 10; ++k) {
      Unknowns xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      std::array<Complex, 10> fp, fm;
      system.evaluate(xp.data(), s.p.data(), fp.data(), nullptr, nullptr);
      system.evaluate(xm.data(), s.p.data(), fm.data(), nullptr, nullptr);
      for (int i = 0; i < 10; ++i) {
        const Complex fd = (fp[i] - fm[i]) / (2 * h);
        EXPECT_NEAR(std::abs(fd - jx[i + 10 * k]), 0, 1e-6 * (1 + std::abs(fd))) << i << "," << k;
      }
    }
    for (int l = 0; l < 40; ++l) {
      Parameters pp = s.p, pm = s.p;
      pp[l] += Complex(0, h);  // a holomorphic function: any direction gives the same derivative
      pm[l] -= Complex(0, h);
      std::array<Complex, 10> fp, fm;
      system.evaluate(x.data(), pp.data(), fp.data(), nullptr, nullptr);
      system.evaluate(x.data(), pm.data(), fm.data(), nullptr, nullptr);
      for (int i = 0; i < 10; ++i) {
        const Complex fd = (fp[i] - fm[i]) / Complex(0, 2 * h);
        EXPECT_NEAR(std::abs(fd - jp[i + 10 * l]), 0, 1e-6 * (1 + std::abs(fd))) << i << "," << l;
      }
    }
  }
}

TEST(SynthesisSystem, DoubleDoubleAgreesAndIsMoreExact) {
  std::mt19937_64 rng(23);
  SynthesisSystem system;
  const auto s = testing::generic_solution(rng);
  std::array<ComplexDD, 10> x;
  std::array<ComplexDD, 40> p;
  for (int k = 0; k < 10; ++k) x[k] = s.x[k] + Complex(0.01, 0.02);
  for (int l = 0; l < 40; ++l) p[l] = s.p[l];
  std::array<ComplexDD, 10> f;
  std::array<ComplexDD, 100> jx;
  std::array<ComplexDD, 400> jp;
  system.evaluate(x.data(), p.data(), f.data(), jx.data(), jp.data());
  std::array<Complex, 10> xd, fd;
  for (int k = 0; k < 10; ++k) xd[k] = homotopy::to_double(x[k]);
  std::array<Complex, 100> jxd;
  std::array<Complex, 400> jpd;
  system.evaluate(xd.data(), s.p.data(), fd.data(), jxd.data(), jpd.data());
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(std::abs(homotopy::to_double(f[i]) - fd[i]), 0, 1e-12 * (1 + std::abs(fd[i])));
  for (int i = 0; i < 100; ++i)
    EXPECT_NEAR(std::abs(homotopy::to_double(jx[i]) - jxd[i]), 0, 1e-12 * (1 + std::abs(jxd[i])));
  for (int i = 0; i < 400; ++i)
    EXPECT_NEAR(std::abs(homotopy::to_double(jp[i]) - jpd[i]), 0, 1e-12 * (1 + std::abs(jpd[i])));
  // Central differences in double-double (h = 1e-10: truncation ~1e-20) confirm the double-double
  // Jacobian far beyond what double can resolve.
  const DD h(1e-10);
  for (int k = 0; k < 10; ++k) {
    std::array<ComplexDD, 10> xp = x, xm = x, fp, fm;
    xp[k] += ComplexDD(h);
    xm[k] -= ComplexDD(h);
    system.evaluate(xp.data(), p.data(), fp.data(), nullptr, nullptr);
    system.evaluate(xm.data(), p.data(), fm.data(), nullptr, nullptr);
    for (int i = 0; i < 10; ++i) {
      const ComplexDD slope = (fp[i] - fm[i]) / ComplexDD(h + h);
      const double err = double(abs(slope - jx[i + 10 * k]));
      EXPECT_LT(err, 1e-15 * (1 + double(abs(slope)))) << i << "," << k;
    }
  }
}

TEST(SynthesisSystem, NewtonReturnsToPlantedGenericSolution) {
  std::mt19937_64 rng(24);
  SynthesisSystem system;
  int converged = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const auto s = testing::generic_solution(rng);
    Unknowns x = s.x;
    for (auto& v : x) v += testing::random_complex(rng, 1e-5);
    const NewtonResult r = newton_refine(system, s.p.data(), x.data());
    double err = 0;
    for (int k = 0; k < 10; ++k) err = std::max(err, std::abs(x[k] - s.x[k]));
    if (r.code == NewtonCode::converged && err < 1e-9) ++converged;
  }
  EXPECT_GE(converged, 9);  // a random planted point may sit near a singular one; almost never
}

}  // namespace
}  // namespace sixbar::mechanism
