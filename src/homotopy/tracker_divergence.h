#pragma once
// Private to tracker.cc (homotopy/tracker_core.h): the tests that stop a path at infinity while it is tracked:
// the valuation test and the stall test.
#include <cmath>

#include "homotopy/tracker_core.h"

namespace sixbar::homotopy {

// One coordinate at one sample of the valuation test: its valuation v (and v_prev at the sample before),
// |x_i|^2 now and then, log of the ratio of the two distances to t_end. Divergent when the valuation
// and the growth log|x_i| / log|t - t_end| are both clearly negative, the valuation is stable and
// |x_i| > 1 (the scale of the weighted norm; near zero valuations swing wildly).
template <class S>
inline bool Tracker::Core<S>::looks_divergent(double v, double v_prev, double a2, double a2_prev, double log_ratio) const {
  const double growth = 0.5 * std::log(a2 / a2_prev) / log_ratio;
  return v < o.endgame.valuation_infinity && growth < o.endgame.valuation_infinity &&
         std::abs(v - v_prev) < o.endgame.valuation_stability &&
         a2 > 1.0;
}

// The valuation test while tracking, at an accepted point v at t beyond divergence.test_norm whose
// velocity is in k1. True when the path is at infinity.
template <class S>
inline bool Tracker::Core<S>::divergence_test(const S* v, S t) {
  const double d = std::sqrt(abs2(t - t_target));
  if (sample_distance > 0 && d > o.divergence.test_ratio * sample_distance) return false;
  const double log_ratio = sample_distance > 0 ? std::log(d / sample_distance) : 0;
  bool infinite = false;
  for (int i = 0; i < n; ++i) {
    const double a2 = abs2(v[i]);
    const double val = a2 < 1e-300 ? 1.0 : real_part((t - t_target) * k1[i] * conj_of(v[i])) / a2;
    const bool diverges = sample_distance > 0 && sample_abs[i] > 0 &&
                          looks_divergent(val, sample_valuation[i], a2, sample_abs[i], log_ratio);
    sample_count[i] = diverges ? sample_count[i] + 1 : 0;
    infinite = infinite || sample_count[i] >= o.divergence.test_samples;
    sample_valuation[i] = val;
    sample_abs[i] = a2;
  }
  sample_distance = d;
  return infinite;
}

// The stall test (TrackerOptions::divergence.stall_ratio) at an accepted point v at t with |x|_inf = norm, whose
// velocity is in k1, against the sample taken stall_window steps before (a sliding window, sampled every
// quarter of it). True when the path is at infinity.
template <class S>
inline bool Tracker::Core<S>::stall_test(const S* v, S t, double norm) {
  const double d = std::sqrt(abs2(t - t_target));
  int largest = 0;
  for (int i = 1; i < n; ++i)
    if (abs2(v[i]) > abs2(v[largest])) largest = i;
  const double a2 = abs2(v[largest]);
  const double val = real_part((t - t_target) * k1[largest] * conj_of(v[largest])) / a2;
  const int oldest = stall_count % kStallSamples;
  const double d0 = stall_distance[oldest], n0 = stall_norm[oldest];
  bool stalled = false;
  if (stall_count >= kStallSamples && d < d0 && norm > n0 && norm > o.divergence.large_norm &&
      d > o.divergence.stall_ratio * d0) {
    const double growth = std::log(norm / n0) / std::log(d / d0);
    stalled = val < o.divergence.stall_valuation && std::abs(growth - val) < o.divergence.stall_tolerance &&
              std::abs(stall_val[oldest] - val) < o.divergence.stall_tolerance;
  }
  stall_distance[oldest] = d;
  stall_norm[oldest] = norm;
  stall_val[oldest] = val;
  ++stall_count;
  return stalled;
}

}  // namespace sixbar::homotopy
