#include "mechanism/uneliminated_system.h"

#include <random>

#include <gtest/gtest.h>

#include "mechanism/newton.h"
#include "test_support.h"

namespace sixbar::mechanism {
namespace {

constexpr int n = kUneliminatedSize;

// The two formulations describe the same solutions: lifting a solution of E = 0 solves eq. 27-34.
TEST(UneliminatedSystem, LiftedGenericSolutionSolvesIt) {
  std::mt19937_64 rng(71);
  UneliminatedSystem system;
  for (int trial = 0; trial < 10; ++trial) {
    const auto s = testing::generic_solution(rng);
    const std::vector<Complex> y = lift_unknowns(s.x, s.p);
    std::vector<Complex> f(n);
    system.evaluate(y.data(), s.p.data(), f.data(), nullptr, nullptr);
    double worst = 0, scale = 0;
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(f[i]));
    for (const Complex& v : y) scale = std::max(scale, std::abs(v));
    EXPECT_LT(worst, 1e-9 * (1 + scale * scale)) << trial;
    // A wrong task does not.
    Parameters other = s.p;
    other[index_S(4)] *= Complex(0.9, 0.3);
    system.evaluate(y.data(), other.data(), f.data(), nullptr, nullptr);
    worst = 0;
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(f[i]));
    EXPECT_GT(worst, 1e-4);
  }
}

TEST(UneliminatedSystem, JacobiansMatchCentralDifferences) {
  std::mt19937_64 rng(72);
  UneliminatedSystem system;
  const auto s = testing::generic_solution(rng);
  std::vector<Complex> y = lift_unknowns(s.x, s.p);
  for (auto& v : y) v += testing::random_complex(rng, 0.05);
  std::vector<Complex> f(n), jy(n * n), jp(n * kNumParameters), fp(n), fm(n);
  system.evaluate(y.data(), s.p.data(), f.data(), jy.data(), jp.data());
  const double h = 1e-6;
  for (int k = 0; k < n; ++k) {
    std::vector<Complex> yp = y, ym = y;
    yp[k] += h;
    ym[k] -= h;
    system.evaluate(yp.data(), s.p.data(), fp.data(), nullptr, nullptr);
    system.evaluate(ym.data(), s.p.data(), fm.data(), nullptr, nullptr);
    for (int i = 0; i < n; ++i) {
      const Complex d = (fp[i] - fm[i]) / (2 * h);
      EXPECT_NEAR(std::abs(d - jy[i + n * k]), 0, 1e-7 * (1 + std::abs(d))) << i << "," << k;
    }
  }
  for (int l = 0; l < kNumParameters; ++l) {
    Parameters pp = s.p, pm = s.p;
    pp[l] += h;
    pm[l] -= h;
    system.evaluate(y.data(), pp.data(), fp.data(), nullptr, nullptr);
    system.evaluate(y.data(), pm.data(), fm.data(), nullptr, nullptr);
    for (int i = 0; i < n; ++i) {
      const Complex d = (fp[i] - fm[i]) / (2 * h);
      EXPECT_NEAR(std::abs(d - jp[i + n * l]), 0, 1e-7 * (1 + std::abs(d))) << i << "," << l;
    }
  }
}

template <class Scalar>
void check_block_arrow_against_dense(std::mt19937_64& rng) {
  UneliminatedSystem system;
  const auto s = testing::generic_solution(rng);
  std::vector<Complex> y = lift_unknowns(s.x, s.p);
  for (auto& v : y) v += testing::random_complex(rng, 0.05);
  std::vector<Complex> f(n), jy(n * n);
  system.evaluate(y.data(), s.p.data(), f.data(), jy.data(), nullptr);
  std::vector<Scalar> a(jy.begin(), jy.end()), b1(n), b2(n);
  for (int i = 0; i < n; ++i) b1[i] = b2[i] = Scalar(testing::random_complex(rng));
  BlockArrowSolver<Scalar> structured;
  homotopy::DenseLU<Scalar> dense(n);
  ASSERT_TRUE(structured.factor(a.data()));
  ASSERT_TRUE(dense.factor(a.data()));
  structured.solve(b1.data());
  dense.solve(b2.data());
  double worst = 0, size = 0;
  for (int i = 0; i < n; ++i) {
    worst = std::max(worst, std::abs(homotopy::to_double(b1[i] - b2[i])));
    size = std::max(size, std::abs(homotopy::to_double(b2[i])));
  }
  EXPECT_LT(worst, 1e-8 * (1 + size));
}

TEST(BlockArrowSolver, AgreesWithDenseLU) {
  std::mt19937_64 rng(73);
  for (int trial = 0; trial < 5; ++trial) {
    check_block_arrow_against_dense<Complex>(rng);
    check_block_arrow_against_dense<homotopy::ComplexDD>(rng);
  }
}

TEST(UneliminatedSystem, NewtonReturnsToLiftedSolution) {
  std::mt19937_64 rng(74);
  UneliminatedSystem system;
  int converged = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const auto s = testing::generic_solution(rng);
    const std::vector<Complex> exact = lift_unknowns(s.x, s.p);
    std::vector<Complex> y = exact;
    for (auto& v : y) v += testing::random_complex(rng, 1e-6);
    const NewtonResult r = newton_refine(system, s.p.data(), y.data());
    double err = 0;
    for (int k = 0; k < n; ++k) err = std::max(err, std::abs(y[k] - exact[k]) / (1 + std::abs(exact[k])));
    if (r.code == NewtonCode::converged && err < 1e-8) ++converged;
  }
  EXPECT_GE(converged, 9);
}

}  // namespace
}  // namespace sixbar::mechanism
