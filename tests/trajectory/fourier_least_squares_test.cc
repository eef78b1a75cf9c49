#include "trajectory/fourier_least_squares.h"

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace sixbar::trajectory {
namespace {

FourierSeries known_series() { return FourierSeries(0.3, {0.5, -0.2, 0.07, 0.01}, {-0.4, 0.15, 0.02, -0.03}); }

// The integral of f''^2 over a period divided by pi, from the coefficients.
double bending(const FourierSeries& f) {
  double sum = 0;
  for (int m = 1; m <= f.order(); ++m) {
    const double a = f.a()[static_cast<std::size_t>(m - 1)], b = f.b()[static_cast<std::size_t>(m - 1)];
    sum += std::pow(m, 4) * (a * a + b * b);
  }
  return sum;
}

// The same integral by the trapezoid rule on f'' (exact for a trigonometric polynomial of this order).
double bending_by_quadrature(const FourierSeries& f) {
  const int n = 256;
  double sum = 0;
  for (int k = 0; k < n; ++k) sum += std::pow(f.second_derivative(2 * M_PI * k / n), 2);
  return sum * 2 / n;
}

std::vector<double> random_angles(std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI);
  std::vector<double> phi(count);
  for (double& p : phi) p = angle(rng);
  return phi;
}

TEST(FourierLeastSquares, RecoversAKnownSeriesFromUnequallySpacedSamples) {
  const FourierSeries f = known_series();
  const std::vector<double> phi = random_angles(20, 7);
  std::vector<double> psi;
  for (double p : phi) psi.push_back(f.value(p));
  const FourierLeastSquaresResult r = fit_fourier_least_squares(phi, psi, 4);
  ASSERT_TRUE(r.is_success());
  EXPECT_FALSE(r.interpolates);
  EXPECT_NEAR(r.series.constant(), f.constant(), 1e-12);
  for (std::size_t m = 0; m < 4; ++m) {
    EXPECT_NEAR(r.series.a()[m], f.a()[m], 1e-12) << m + 1;
    EXPECT_NEAR(r.series.b()[m], f.b()[m], 1e-12) << m + 1;
  }
  EXPECT_LT(r.rms_residual, 1e-12);
}

TEST(FourierLeastSquares, NoisySamplesLeaveOrthogonalResiduals) {
  // The least-squares residual is orthogonal to every basis function: the normal equations.
  const std::vector<double> phi = random_angles(30, 11);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.1);
  std::vector<double> psi;
  for (double p : phi) psi.push_back(known_series().value(p) + noise(rng));
  const FourierLeastSquaresResult r = fit_fourier_least_squares(phi, psi, 3);
  ASSERT_TRUE(r.is_success());
  for (int m = 0; m <= 3; ++m) {
    double along_cos = 0, along_sin = 0;
    for (std::size_t j = 0; j < phi.size(); ++j) {
      const double residual = r.series.value(phi[j]) - psi[j];
      along_cos += residual * std::cos(m * phi[j]);
      along_sin += residual * std::sin(m * phi[j]);
    }
    EXPECT_NEAR(along_cos, 0, 1e-12) << m;
    EXPECT_NEAR(along_sin, 0, 1e-12) << m;
  }
}

TEST(FourierLeastSquares, FewSamplesGiveTheInterpolantThatBendsLeast) {
  const std::vector<double> phi = random_angles(6, 5);
  const std::vector<double> psi = {0.2, -0.5, 1.1, 0.4, -0.3, 0.0};
  const int order = 5;
  const FourierLeastSquaresResult r = fit_fourier_least_squares(phi, psi, order);
  ASSERT_TRUE(r.is_success());
  EXPECT_TRUE(r.interpolates);
  for (std::size_t j = 0; j < phi.size(); ++j) EXPECT_NEAR(r.series.value(phi[j]), psi[j], 1e-12) << j;
  EXPECT_NEAR(bending(r.series), bending_by_quadrature(r.series), 1e-9 * (1 + bending(r.series)));

  // Every other interpolant differs by a series vanishing at the samples: a kernel vector of the design
  // matrix. Adding any of them bends more.
  Eigen::MatrixXd A(phi.size(), 2 * order + 1);
  for (std::size_t j = 0; j < phi.size(); ++j) {
    A(static_cast<Eigen::Index>(j), 0) = 1;
    for (int m = 1; m <= order; ++m) {
      A(static_cast<Eigen::Index>(j), 2 * m - 1) = std::cos(m * phi[j]);
      A(static_cast<Eigen::Index>(j), 2 * m) = std::sin(m * phi[j]);
    }
  }
  const Eigen::MatrixXd kernel = Eigen::FullPivLU<Eigen::MatrixXd>(A).kernel();
  ASSERT_EQ(kernel.cols(), 2 * order + 1 - static_cast<int>(phi.size()));
  for (Eigen::Index col = 0; col < kernel.cols(); ++col) {
    for (double t : {-0.1, 0.01, 0.3}) {
      std::vector<double> a, b;
      for (int m = 1; m <= order; ++m) {
        a.push_back(r.series.a()[static_cast<std::size_t>(m - 1)] + t * kernel(2 * m - 1, col));
        b.push_back(r.series.b()[static_cast<std::size_t>(m - 1)] + t * kernel(2 * m, col));
      }
      const FourierSeries other(r.series.constant() + t * kernel(0, col), a, b);
      EXPECT_NEAR(other.value(phi[0]), psi[0], 1e-9);
      EXPECT_GT(bending(other), bending(r.series)) << col << " " << t;
    }
  }
}

TEST(FourierLeastSquares, RefusesWhatDoesNotDetermineASeries) {
  const std::vector<double> phi = {0.5, 0.5 + 2 * M_PI, 1.0};  // one crank angle twice, two values
  const std::vector<double> psi = {0.1, 0.2, 0.3};
  EXPECT_EQ(fit_fourier_least_squares(phi, psi, 2).status, FitStatus::kTooFewSamples);
  EXPECT_EQ(fit_fourier_least_squares({}, {}, 2).status, FitStatus::kTooFewSamples);
  EXPECT_EQ(fit_fourier_least_squares(phi, psi, -1).status, FitStatus::kBadOrder);
  const std::vector<double> short_psi = {0.1};
  EXPECT_EQ(fit_fourier_least_squares(phi, short_psi, 1).status, FitStatus::kSizeMismatch);
  const std::vector<double> bad = {0.1, NAN, 0.3};
  EXPECT_EQ(fit_fourier_least_squares(phi, bad, 1).status, FitStatus::kNonFinite);
}

}  // namespace
}  // namespace sixbar::trajectory
