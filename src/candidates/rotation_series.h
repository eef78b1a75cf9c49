#pragma once
// A Fourier series evaluated through the powers of e^{i phi}: one sincos an evaluation instead of one a
// harmonic (trajectory::FourierSeries::value), for the structural error over every sample of a working
// branch; the powers drift by about m ulp at harmonic m, far below the task tolerance.
#include <complex>

#include "trajectory/fourier_series.h"

namespace sixbar::candidates {

inline double rotation_series_value(const trajectory::FourierSeries& series, double phi) {
  const std::complex<double> z = std::polar(1.0, phi);
  std::complex<double> w = z;
  double f = series.constant();
  const auto& a = series.a();
  const auto& b = series.b();
  for (std::size_t i = 0; i < a.size(); ++i, w *= z) f += a[i] * w.real() + b[i] * w.imag();  // paper eq. 25
  return f;
}

}  // namespace sixbar::candidates
