// homotopy::CaptureRecapture: probes drawn uniformly from N orbits, each known with probability K/N,
// give back N within a few of the reported standard errors; the main-graph fallback is K over the
// known fraction of arrivals.
#include "homotopy/capture_recapture.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace sixbar::homotopy {
namespace {

TEST(CaptureRecapture, ProbeReturnsEstimateTheTotalWithinTheirError) {
  constexpr std::size_t kTotal = 5000;
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::size_t> orbit(0, kTotal - 1);
  CaptureRecapture estimate;
  EXPECT_EQ(estimate.estimate(0).orbits, 0.0);  // nothing yet
  // The known set grows from 1000 to 3000 orbits (orbits 0..K-1) while 3000 probes return.
  for (std::size_t i = 0; i < 3000; ++i) {
    const std::size_t known = 1000 + 2 * i / 3;
    estimate.add_probe_return(orbit(rng) < known, known);
  }
  const OrbitEstimate e = estimate.estimate(3000);
  EXPECT_EQ(e.returns, 2000u);  // the last 2000 only
  ASSERT_GT(e.error, 0);
  EXPECT_LT(std::abs(e.orbits - static_cast<double>(kTotal)), 4 * e.error) << e.orbits << " +- " << e.error;
}

TEST(CaptureRecapture, WithoutProbesTheKnownFractionOfArrivalsStandsIn) {
  CaptureRecapture estimate;
  for (int i = 0; i < 400; ++i) estimate.add_base_arrival(i % 4 == 0);  // a quarter known
  const OrbitEstimate e = estimate.estimate(100);
  EXPECT_DOUBLE_EQ(e.orbits, 400.0);
  EXPECT_EQ(e.returns, 0u);
  EXPECT_EQ(e.error, 0.0);
}

}  // namespace
}  // namespace sixbar::homotopy
