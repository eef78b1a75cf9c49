#include "trajectory/fourier_fit.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "trajectory/angle_unwrap.h"

namespace sixbar::trajectory {
namespace {

FourierSeries random_series(std::mt19937_64& rng, int order) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> a(static_cast<std::size_t>(order)), b(static_cast<std::size_t>(order));
  for (auto& x : a) x = u(rng);
  for (auto& x : b) x = u(rng);
  return FourierSeries(u(rng), a, b);
}

TEST(CrankPairing, AnglesFollowEq22) {
  const auto literal = crank_angles(5, FourierConvention::kLiteral);
  ASSERT_EQ(literal.size(), 5u);
  EXPECT_DOUBLE_EQ(literal[0], 0);
  EXPECT_DOUBLE_EQ(literal[4], 2 * std::numbers::pi);  // phi_n = 2 pi
  EXPECT_DOUBLE_EQ(literal[1], std::numbers::pi / 2);
  const auto periodic = crank_angles(4, FourierConvention::kPeriodic);
  EXPECT_DOUBLE_EQ(periodic[3], 3 * std::numbers::pi / 2);
}

TEST(FourierFit, PeriodicSamplesOfASeriesGiveItBack) {
  std::mt19937_64 rng(51);
  for (int order = 0; order <= 8; ++order) {
    const FourierSeries f = random_series(rng, order);
    const int n = 2 * order + 2 + order % 3;
    const auto phi = crank_angles(n, FourierConvention::kPeriodic);
    std::vector<double> psi;
    for (double p : phi) psi.push_back(f.value(p));
    const FourierFitResult r = fit_fourier_series(phi, psi, order, FourierConvention::kPeriodic);
    ASSERT_TRUE(r.is_success());
    EXPECT_NEAR(r.series.constant(), f.constant(), 1e-12);
    for (int m = 0; m < order; ++m) {
      EXPECT_NEAR(r.series.a()[static_cast<std::size_t>(m)], f.a()[static_cast<std::size_t>(m)], 1e-12);
      EXPECT_NEAR(r.series.b()[static_cast<std::size_t>(m)], f.b()[static_cast<std::size_t>(m)], 1e-12);
    }
    EXPECT_LT(r.rms_residual, 1e-12);
  }
}

TEST(FourierFit, LiteralNormalizationIsTwoOverNMinusOne) {
  // Eq. 25 as printed on samples of cos(phi) at phi_k = 2 pi (k-1)/(n-1): the sum over k counts phi = 0
  // and phi = 2 pi both, sum cos^2 = (n - 1)/2 + 1, so a_1 = 1 + 2/(n-1).
  for (int n : {9, 25, 252}) {
    const auto phi = crank_angles(n, FourierConvention::kLiteral);
    std::vector<double> psi;
    for (double p : phi) psi.push_back(std::cos(p));
    const FourierFitResult r = fit_fourier_series(phi, psi, 1, FourierConvention::kLiteral);
    ASSERT_TRUE(r.is_success());
    EXPECT_NEAR(r.series.a()[0], 1 + 2.0 / (n - 1), 1e-12) << n;
    EXPECT_NEAR(r.series.b()[0], 0, 1e-12);
  }
}

TEST(FourierSeries, DerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(52);
  std::uniform_real_distribution<double> angle(-7, 7);
  for (int s = 0; s < 50; ++s) {
    const FourierSeries f = random_series(rng, 1 + s % 7);
    const double phi = angle(rng), h = 1e-4;
    const double d1 = (f.value(phi + h) - f.value(phi - h)) / (2 * h);
    const double d2 = (f.value(phi + h) - 2 * f.value(phi) + f.value(phi - h)) / (h * h);
    EXPECT_NEAR(f.derivative(phi), d1, 1e-6);
    EXPECT_NEAR(f.second_derivative(phi), d2, 1e-4);
    EXPECT_NEAR(f.value(phi + 2 * std::numbers::pi), f.value(phi), 1e-12);  // periodic
  }
}

TEST(FourierFit, MisuseIsAStatus) {
  const std::vector<double> phi = {0, 1, 2}, psi = {1, 2, 3}, short_psi = {1, 2};
  EXPECT_EQ(fit_fourier_series(phi, psi, 2, FourierConvention::kPeriodic).status, FitStatus::kTooFewSamples);
  EXPECT_EQ(fit_fourier_series(phi, psi, -1, FourierConvention::kPeriodic).status, FitStatus::kBadOrder);
  EXPECT_EQ(fit_fourier_series(phi, short_psi, 1, FourierConvention::kPeriodic).status, FitStatus::kSizeMismatch);
  const std::vector<double> bad = {1, std::nan(""), 3};
  EXPECT_EQ(fit_fourier_series(phi, bad, 1, FourierConvention::kPeriodic).status, FitStatus::kNonFinite);
}

TEST(AngleUnwrap, RemovesTwoPiJumpsAndKeepsTheFunction) {
  std::mt19937_64 rng(53);
  std::uniform_int_distribution<int> turns(-3, 3);
  std::vector<double> smooth, wrapped;
  for (int k = 0; k < 400; ++k) {
    const double t = 2 * std::numbers::pi * k / 400;
    smooth.push_back(0.3 + 4 * std::sin(t));  // spans more than 2 pi
    wrapped.push_back(smooth.back() + 2 * std::numbers::pi * turns(rng));
  }
  unwrap_angles(wrapped);
  const double offset = wrapped[0] - smooth[0];
  EXPECT_NEAR(std::remainder(offset, 2 * std::numbers::pi), 0, 1e-12);
  for (std::size_t k = 0; k < smooth.size(); ++k) EXPECT_NEAR(wrapped[k] - offset, smooth[k], 1e-12);
}

}  // namespace
}  // namespace sixbar::trajectory
