#pragma once
// The member of its orbit that a final-stretch path starts from. The group's maps carry a path to a path
// (mechanism/symmetry.h), so every member of the cognate triple reaches the same orbit at the task, but
// the maps are rational and the members' paths are not equally easy to track: the member of smallest
// condition number at the middle point takes fewer steps than the stored one (docs/benchmarks.md).
// Synthesis and the route pilot start the final stretch from it (SynthesisOptions::best_conditioned_start).
#include <cstddef>
#include <vector>

#include "homotopy/homotopy.h"

namespace sixbar::synthesis {

// The condition number of h's Jacobian at (x, t) (homotopy::condition_number, as the tracker measures it);
// infinity where the Jacobian is singular.
double condition_number(const homotopy::Homotopy& h, const homotopy::Complex* x, homotopy::Complex t);

// For every index i in `which`, replaces points[10 i .. 10 i + 9] (a solution of h at t) by the member of
// its cognate triple (mechanism::orbit(), members 0-2) of smallest condition number there; a point whose
// orbit is undefined stays. On `threads` threads (0: all cores).
void choose_best_conditioned_cognates(const homotopy::Homotopy& h, homotopy::Complex t,
                                      std::vector<homotopy::Complex>& points, const std::vector<std::size_t>& which,
                                      int threads);

}  // namespace sixbar::synthesis
