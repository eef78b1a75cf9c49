#pragma once
// The discrete Fourier fit of paper eq. 24-25 for samples (phi_k, psi_k), k = 1..n.
#include <span>

#include "trajectory/crank_pairing.h"
#include "trajectory/fourier_series.h"

namespace sixbar::trajectory {

enum class FitStatus {
  kSuccess,
  kBadOrder,       // order < 0
  kTooFewSamples,  // n < 2 order + 1: the coefficients are not determined by the samples
  kSizeMismatch,   // phi and psi differ in length
  kNonFinite,      // a sample is NaN or infinite
};

struct FourierFitResult {
  FitStatus status = FitStatus::kSuccess;
  FourierSeries series;
  double rms_residual = 0;  // sqrt(mean (f(phi_k) - psi_k)^2) over the samples

  bool is_success() const { return status == FitStatus::kSuccess; }
};

// a_m = N sum psi_k cos(m phi_k), b_m = N sum psi_k sin(m phi_k) with N = 2 / (n - 1) (kLiteral, paper
// eq. 25) or 2 / n (kPeriodic); the constant is the mean of psi_k, which is what Table 2 prints as a0
// (docs/equations.md §1). phi is used as given; the normalization assumes it is spaced as the convention says.
FourierFitResult fit_fourier_series(std::span<const double> phi, std::span<const double> psi, int order,
                                    FourierConvention convention);

}  // namespace sixbar::trajectory
