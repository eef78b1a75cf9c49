#include "trajectory/fourier_fit.h"

#include <cmath>
#include <vector>

namespace sixbar::trajectory {

FourierFitResult fit_fourier_series(std::span<const double> phi, std::span<const double> psi, int order,
                                    FourierConvention convention) {
  FourierFitResult out;
  const std::size_t n = psi.size();
  if (order < 0) {
    out.status = FitStatus::kBadOrder;
    return out;
  }
  if (phi.size() != n) {
    out.status = FitStatus::kSizeMismatch;
    return out;
  }
  if (n < static_cast<std::size_t>(2 * order + 1) || n < 2) {
    out.status = FitStatus::kTooFewSamples;
    return out;
  }
  double sum = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(phi[k]) || !std::isfinite(psi[k])) {
      out.status = FitStatus::kNonFinite;
      return out;
    }
    sum += psi[k];
  }
  const double N = convention == FourierConvention::kLiteral ? 2.0 / static_cast<double>(n - 1)  // paper eq. 25
                                                             : 2.0 / static_cast<double>(n);
  std::vector<double> a(static_cast<std::size_t>(order)), b(static_cast<std::size_t>(order));
  for (int m = 1; m <= order; ++m) {
    double sa = 0, sb = 0;
    for (std::size_t k = 0; k < n; ++k) {
      sa += psi[k] * std::cos(m * phi[k]);
      sb += psi[k] * std::sin(m * phi[k]);
    }
    a[static_cast<std::size_t>(m - 1)] = N * sa;
    b[static_cast<std::size_t>(m - 1)] = N * sb;
  }
  out.series = FourierSeries(sum / static_cast<double>(n), std::move(a), std::move(b));  // docs/equations.md §1
  double squares = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = out.series.value(phi[k]) - psi[k];
    squares += r * r;
  }
  out.rms_residual = std::sqrt(squares / static_cast<double>(n));
  return out;
}

}  // namespace sixbar::trajectory
