#pragma once
// The preimage of a planted linkage at the generic parameters: the path that synthesis of the planted
// task tracks to that linkage, found by tracking backwards from it. With a partial generic set (tests,
// benchmarks), adding the preimage's orbit to the set makes the planted linkage reachable, so that a miss
// means a lost path, not an incomplete set (tests/synthesis, bench/synthesis/planted_synthesis_bench).
#include <cstdint>
#include <limits>

#include "homotopy/path_result.h"
#include "mechanism/linkage.h"
#include "mechanism/synthesis_system.h"
#include "synthesis/generic_set.h"
#include "synthesis/tracker_presets.h"

namespace sixbar::synthesis {

// From a task back to the generic parameters: the final-stretch tracker with its double-double pass and
// 20,000 steps, without the stop norm and the stall test (a generic target has no endpoint at infinity).
inline constexpr homotopy::TrackerOptions kPreimageTracker = [] {
  homotopy::TrackerOptions o = kFinalStretchTracker;
  o.step.max_steps = 20000;
  o.divergence.stop_norm = std::numeric_limits<double>::infinity();
  o.divergence.stall_ratio = 0;
  o.precision.double_double_pass = true;
  return o;
}();

struct PlantedPreimage {
  // The task as rounded to double has its own exact solution near the planted linkage (1e-5 away at
  // condition 1e12, 1e-2 at 1e15): the planted unknowns taken there by Newton in double-double, then
  // refined and classified by Tracker::refine. This, not the planted linkage, is what synthesis must
  // return; `at_task.condition` is its condition number.
  homotopy::PathResult at_task;
  // at_task tracked from the task to the generic parameters along the arc synthesis tracks back (the
  // gamma of `seed` inverted: gamma and 1 / gamma trace one arc), with
  // kPreimageTracker, and where that fails once more with steps aimed 100 times
  // tighter (up to 200,000 of them). It is tracked from at_task.x even when the refinement failed; not
  // tracked (code newton_failed, no x) when the caller asked for at_task only.
  homotopy::PathResult preimage;

  bool ok() const { return homotopy::is_success(at_task.code) && homotopy::is_success(preimage.code); }
  // The linkage of at_task.x (meaningful when the refinement succeeded).
  mechanism::Linkage linkage() const;
};

// `seed` is the SynthesisOptions::seed of the synthesis the preimage is for: another gamma is another arc,
// which may take the linkage to another preimage. Only the generic set's parameters are used; add
// `preimage.x` to its representatives to synthesize from the set with the planted linkage's path in it.
PlantedPreimage planted_preimage(const mechanism::Parameters& task, const mechanism::Linkage& planted,
                                 const GenericSet& generic, std::uint64_t seed, bool track_preimage = true);

}  // namespace sixbar::synthesis
