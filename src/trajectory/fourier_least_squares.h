#pragma once
// A Fourier series of a given order through samples (phi_j, psi_j) at arbitrary crank angles: the least
// squares fit when the samples determine the 2 o + 1 coefficients, and otherwise, among the series that
// pass through every sample, the one that bends least (least integral of f''^2 over a period). The
// discrete formulas of fourier_fit.h need equally spaced samples; the wingtip's crank angles are not.
#include <span>

#include "trajectory/fourier_fit.h"
#include "trajectory/fourier_series.h"

namespace sixbar::trajectory {

struct FourierLeastSquaresResult {
  // kTooFewSamples: no sample, or the samples repeat a crank angle (mod 2 pi) so that the system is singular.
  FitStatus status = FitStatus::kSuccess;
  FourierSeries series;
  double rms_residual = 0;   // sqrt(mean (f(phi_j) - psi_j)^2)
  bool interpolates = false; // fewer samples than coefficients: the series passes through every sample

  bool is_success() const { return status == FitStatus::kSuccess; }
};

FourierLeastSquaresResult fit_fourier_least_squares(std::span<const double> phi, std::span<const double> psi,
                                                    int order);

}  // namespace sixbar::trajectory
