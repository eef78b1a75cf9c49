#pragma once
// The first stretch of synthesis (synthesis/synthesize.h): the set's parameters to the route's middle
// point (synthesis/route.h), where the final stretch starts. Every solution there is isolated and
// nonsingular, so two paths that arrive in one orbit mean a jump (homotopy/distinct_endpoints.h): both
// are retracked, as are the (rare) failures, round by round until no two paths share an orbit (one round
// is not enough: a loose tracker leaves chains of jumps, docs/benchmarks.md); what still collides or
// fails is tracked once more with tight steps, and an orbit no path reached is sought through the other
// members of its start's orbit.
#include <cstddef>
#include <vector>

#include "homotopy/homotopy.h"
#include "homotopy/solve.h"
#include "mechanism/symmetry.h"
#include "synthesis/pass_totals.h"

namespace sixbar::synthesis {

// What the first stretch's passes read.
struct FirstStretchInput {
  const homotopy::Homotopy& homotopy;                       // the first stretch, t = 1 -> 0
  const std::vector<std::vector<homotopy::Complex>>& starts;  // one per path, the set's representatives
  const mechanism::StephensonGroupAction& group;
  double duplicate_tolerance;  // relative, distinct points of the middle point's solutions
  homotopy::SolveOptions solve;  // threads, lanes, progress, remote; each pass sets its tracker
};

// Its trackers, one per pass (synthesis/tracker_presets.h).
struct FirstStretchTrackers {
  homotopy::TrackerOptions first;  // every path
  bool lockstep = false;           // the first pass four paths at a time (homotopy::SolveOptions::lockstep)
  homotopy::TrackerOptions retry;  // failures and duplicates, round by round
  homotopy::TrackerOptions tight;  // what the retry left colliding or failed on, and the orbits' members
};

struct FirstStretch {
  std::vector<homotopy::Complex> near;  // each path's point at the middle, 10 values a path (by path number)
  std::vector<std::size_t> arrived;     // the paths that reached the middle point, ascending
  LostPaths lost;                       // the paths that did not
  std::size_t retracked = 0;         // SynthesisSummary::first_retracked
  std::size_t colliding = 0;         // SynthesisSummary::first_colliding
  std::size_t through_cognates = 0;  // SynthesisSummary::first_through_cognates
  PassCost cost;                     // all its passes
};

FirstStretch track_first_stretch(const FirstStretchInput& in, const FirstStretchTrackers& trackers);

}  // namespace sixbar::synthesis
