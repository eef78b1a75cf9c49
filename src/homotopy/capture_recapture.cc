#include "homotopy/capture_recapture.h"

#include <algorithm>
#include <cmath>

namespace sixbar::homotopy {

void CaptureRecapture::add_probe_return(bool known, std::size_t known_orbits) {
  probe_returns_.push_back({known, known_orbits});
  probe_known_ += known;
  probe_known_total_ += static_cast<double>(known_orbits);
  if (probe_returns_.size() > 2000) {
    probe_known_ -= probe_returns_.front().first;
    probe_known_total_ -= static_cast<double>(probe_returns_.front().second);
    probe_returns_.pop_front();
  }
}

void CaptureRecapture::add_base_arrival(bool known) {
  recent_known_.push_back(known);
  recent_known_count_ += recent_known_.back();
  if (recent_known_.size() > 4000) {
    recent_known_count_ -= recent_known_.front();
    recent_known_.pop_front();
  }
}

OrbitEstimate CaptureRecapture::estimate(std::size_t known_orbits) const {
  OrbitEstimate e;
  if (probe_returns_.size() >= 100 && probe_known_ > 0) {
    // Each return is known with probability K_i / N: N = sum K_i / (returns known).
    e.orbits = probe_known_total_ / static_cast<double>(probe_known_);
    e.returns = probe_returns_.size();
    const double known = std::min(1.0, static_cast<double>(known_orbits) / e.orbits);
    e.error = e.orbits * std::sqrt((1 - known) / (known * static_cast<double>(e.returns)));
  } else if (recent_known_.size() >= 200 && recent_known_count_ > 0) {
    e.orbits = static_cast<double>(known_orbits) * static_cast<double>(recent_known_.size()) /
               static_cast<double>(recent_known_count_);
  }
  return e;
}

}  // namespace sixbar::homotopy
