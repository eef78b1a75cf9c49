#pragma once
// What the tracking passes of synthesis (synthesis/synthesize.h) share: the solve options of a pass, made
// from the common ones and the pass' own tracker, and what a pass cost and gave up on, as counts that add
// up over passes (a stretch's totals are the sums of its passes' results).
#include <cstddef>

#include "homotopy/solve.h"

namespace sixbar::synthesis {

// `solve` (threads, lanes, progress, remote) tracking with `tracker`, in lock-step or not.
inline homotopy::SolveOptions with_tracker(homotopy::SolveOptions solve, const homotopy::TrackerOptions& tracker,
                                           bool lockstep) {
  solve.tracker = tracker;
  solve.lockstep = lockstep;
  return solve;
}

// The work of one or more tracking passes.
struct PassCost {
  double seconds = 0;             // wall time of their track_paths calls
  std::size_t steps = 0;          // accepted and rejected, double-double included
  std::size_t double_double = 0;  // paths retracked in double-double

  static PassCost of(const homotopy::SolveSummary& s) { return {s.seconds, s.steps, s.double_double}; }
  PassCost& operator+=(const PassCost& o) {
    seconds += o.seconds;
    steps += o.steps;
    double_double += o.double_double;
    return *this;
  }
};

// Paths that ended without a finite nonsingular endpoint for good, by how they ended.
struct LostPaths {
  std::size_t at_infinity = 0, singular = 0, failed = 0;

  LostPaths& operator+=(const LostPaths& o) {
    at_infinity += o.at_infinity;
    singular += o.singular;
    failed += o.failed;
    return *this;
  }
};

}  // namespace sixbar::synthesis
