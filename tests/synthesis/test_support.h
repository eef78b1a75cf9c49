#pragma once
// Shared helpers of the synthesis tests: a small generic set (monodromy stopped after a few orbits; tests
// never run the full set), the task-space set derived from it, and parameter vectors as
// mechanism::Parameters.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "support/planted_cases.h"

#include "synthesis/generic_set.h"
#include "support/planted_preimage.h"
#include "synthesis/synthesize.h"
#include "synthesis/task_space_set.h"

namespace sixbar::synthesis::testing {

inline GenericSet small_generic_set(std::size_t orbits) {
  GenericSetOptions options;
  options.threads = 2;
  options.seed = 7;
  options.target_orbits = orbits;
  return compute_generic_set(options);
}

// The task-space set derived from small_generic_set(orbits).
inline GenericSet small_task_space_set(std::size_t orbits) {
  TaskSpaceSetOptions derive;
  derive.threads = 2;
  return derive_task_space_set(small_generic_set(orbits), derive);
}

// Case `number` (from 0) of the bench's badly conditioned planted cases
// (bench/synthesis/cases/hard-conditioned-40.jsonl, written by bench/synthesis/hard_cases).
inline mechanism::PlantedCase hard_case(int number) {
  return mechanism::read_planted_cases(std::string(SIXBAR_SOURCE_DIR) +
                                       "/bench/synthesis/cases/hard-conditioned-40.jsonl")
      .at(static_cast<std::size_t>(number));
}

inline mechanism::Parameters as_parameters(const std::vector<Complex>& p) {
  mechanism::Parameters out;
  std::copy(p.begin(), p.end(), out.begin());
  return out;
}

// `set` with the planted linkage's preimage added as one more orbit.
inline GenericSet with_preimage(const GenericSet& set, const PlantedPreimage& path) {
  GenericSet out = set;
  out.representatives.insert(out.representatives.end(), path.preimage.x.begin(), path.preimage.x.end());
  return out;
}

// The distance (max over the five joints) from `linkage` to the nearest physical solution synthesized.
inline double nearest_linkage(const SynthesisResult& result, const mechanism::Linkage& linkage) {
  double best = 1e300;
  for (const auto& s : result.linkages) best = std::min(best, mechanism::joint_distance(s.linkage, linkage));
  return best;
}

}  // namespace sixbar::synthesis::testing
