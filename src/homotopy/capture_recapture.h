#pragma once
// The running estimate of how many orbits a monodromy run will find (Lincoln-Petersen capture-recapture,
// docs/equations.md §7). Probe endpoints, fresh random solutions tracked to the base, are each already
// known with probability K/N for K known of N: N = sum K_i / (returns known), over the last 2000 returns.
// Without probes, the known fraction of recent main-graph arrivals at the base stands in; it runs high
// while the set grows.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>

namespace sixbar::homotopy {

struct OrbitEstimate {
  double orbits = 0;        // 0: not yet
  std::size_t returns = 0;  // probe returns it rests on (0: from main-graph arrivals)
  double error = 0;         // its standard error (probes only)
};

class CaptureRecapture {
 public:
  // A probe's endpoint: known at the base or not, when `known_orbits` were known there.
  void add_probe_return(bool known, std::size_t known_orbits);
  // A main-graph path's arrival at the base: known there or not.
  void add_base_arrival(bool known);
  std::size_t probe_returns() const { return probe_returns_.size(); }
  OrbitEstimate estimate(std::size_t known_orbits) const;

 private:
  std::deque<std::uint8_t> recent_known_;
  std::size_t recent_known_count_ = 0;
  std::deque<std::pair<std::uint8_t, std::size_t>> probe_returns_;
  std::size_t probe_known_ = 0;
  double probe_known_total_ = 0;
};

}  // namespace sixbar::homotopy
