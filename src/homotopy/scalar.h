#pragma once
// Small helpers that let the tracker's templated core run on Complex and ComplexDD alike.
#include <cmath>
#include <complex>

#include "homotopy/double_double.h"

namespace sixbar::homotopy {

// |z|^2 in double precision (the leading part is all a norm or a test needs).
inline double abs2(const std::complex<double>& z) { return z.real() * z.real() + z.imag() * z.imag(); }
inline double abs2(const ComplexDD& z) { return z.re.hi * z.re.hi + z.im.hi * z.im.hi; }
inline bool is_finite(const std::complex<double>& z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }
inline bool is_finite(const ComplexDD& z) { return std::isfinite(z.re.hi) && std::isfinite(z.im.hi); }
inline double real_part(const std::complex<double>& z) { return z.real(); }
inline double real_part(const ComplexDD& z) { return z.re.hi; }
inline std::complex<double> conj_of(const std::complex<double>& z) { return std::conj(z); }
inline ComplexDD conj_of(const ComplexDD& z) { return conj(z); }

}  // namespace sixbar::homotopy
