#pragma once
// The way synthesis goes from a set's parameters to a task, as two legs of gamma-trick parameter
// homotopies (homotopy::ParameterHomotopy) in the coordinates of the set's TrackingSpace: the first
// stretch and the final stretch, which ends at the task. synthesize tracks forwards along the route,
// planted_preimage backwards (each leg with 1/gamma traces the same arc).
//
// The route is one arc p_task + tau(t) (p_set - p_task), tau the gamma trick of the seed's gamma, in the
// tracking space's coordinates, split at t = final_stretch into two legs (the split keeps the arc): the
// first stretch and the final stretch. Legs along the geodesic of each u_k in C*, which keep away from
// u_k = 0, took more steps and were not kept (docs/benchmarks.md, "Tried and not kept").
#include <vector>

#include "homotopy/system.h"
#include "synthesis/tracking_space.h"

namespace sixbar::synthesis {

struct Leg {
  std::vector<Complex> from, to;  // coordinates in the tracking space
  Complex gamma;
};

struct Route {
  Leg first_stretch, final_stretch;  // the first ends where the final starts
};

// `set` and `task` in 40 parameters.
Route synthesis_route(const GenericSet& set, const mechanism::Parameters& task, Complex gamma, double final_stretch);

}  // namespace sixbar::synthesis
