#pragma once
// Final-stretch paths that did not end finite nonsingular, tried again in the cognates of their orbit.
//
// The group's maps (mechanism/symmetry.h) act on x alone, so they carry a path of any parameter homotopy
// to a path of it, and an orbit of isolated solutions is nonsingular in all its members or in none. But
// they are rational maps (lambda = (C - G) / (H - G)), and at a real task the members of one orbit can end
// very differently: one above max_condition or at the degenerate C = G = H (where the maps are 0/0), its
// cognates at nonsingular solutions (figures: docs/benchmarks.md).
//
// Each stopped path is tried in its two cognates kappa1 x and kappa2 x; the relabelled members sigma x are
// the same geometries with their coordinates permuted, and equally conditioned. A path that ended at the
// task (t = 0) has its cognates refined there first. What that leaves unresolved is tracked over the
// final stretch from the cognates of its middle point. The best conditioned cognate that ends finite
// nonsingular stands for the orbit.
#include <cstddef>
#include <functional>
#include <vector>

#include "homotopy/path_result.h"
#include "homotopy/solve.h"

namespace sixbar::synthesis {

struct StoppedPath {
  std::size_t path = 0;         // the path's number, as `middle` takes it
  homotopy::PathResult result;  // where it stopped
};

struct CognateRescue {
  // Per stopped path, in the order given: the best conditioned cognate endpoint that is finite
  // nonsingular, or (code other than success) none.
  std::vector<homotopy::PathResult> endpoints;
  std::size_t rescued = 0;         // stopped paths with a finite nonsingular cognate
  std::size_t tracked = 0;         // cognates tracked from the middle point
  double seconds = 0;              // both passes
  std::size_t steps = 0;           // both passes, accepted and rejected
  std::size_t double_double = 0;   // cognates retracked in double-double
};

// `final_stretch` runs from the middle point (t = 1) to the task (t = 0); `middle(path)` is a path's start
// there (10 values). `solve` gives the threads and lanes; its tracker is replaced by `at_task` for the
// refinement of endpoints at t = 0 and by `from_middle` for the tracking from the middle point.
CognateRescue rescue_by_cognates(const homotopy::Homotopy& final_stretch, const std::vector<StoppedPath>& stopped,
                                 const std::function<const homotopy::Complex*(std::size_t path)>& middle,
                                 homotopy::SolveOptions solve, const homotopy::TrackerOptions& at_task,
                                 const homotopy::TrackerOptions& from_middle);

}  // namespace sixbar::synthesis
