#pragma once
// The choice of the route's gamma by a pilot (synthesis/route.h). Every gamma off a finite set of real
// curves gives a route along which the paths stay apart, but how far apart differs, and with it the steps a
// path (docs/benchmarks.md). The pilot tracks an evenly spaced sample of the set's paths along the
// route of each candidate seed, over both stretches as synthesis tracks them (from a task-space set: the
// quick final pass, then the careful one for the paths it did not end finite), and picks the seed whose
// sample took the fewest steps (accepted and rejected; each path's at most twice the sample's median,
// so that the rare crawling path does not decide). Candidate 0 is SynthesisOptions::seed itself;
// each candidate is a random gamma, so the choice keeps the gamma trick's probability-one guarantee.
#include <cstdint>
#include <vector>

#include "mechanism/synthesis_system.h"
#include "synthesis/generic_set.h"
#include "synthesis/synthesize.h"

namespace sixbar::synthesis {

struct RoutePilot {
  std::uint64_t seed = 0;   // the chosen candidate's seed (SynthesisOptions::seed for another run to reuse)
  int candidate = 0;        // its index among the candidates
  std::size_t paths = 0;    // sample paths a candidate (0: no pilot ran)
  std::vector<std::size_t> steps;  // a candidate: its sample's steps over both stretches, as compared
  double seconds = 0;
};

// The seed of candidate k of options.seed (k = 0: options.seed).
std::uint64_t route_candidate_seed(std::uint64_t seed, int k);

// Runs the pilot over options.route_candidates candidates, each on the same sample of
// min(pilot_paths, orbits / pilot_share) paths. With one candidate, or a sample under 16 paths (under
// pilot_paths where that is smaller), none runs and the result is candidate 0.
RoutePilot pilot_route(const mechanism::Parameters& task, const GenericSet& set, const SynthesisOptions& options);

}  // namespace sixbar::synthesis
