#pragma once
// Shared helpers of the synthesis tests: a small generic set (monodromy stopped after a few orbits; tests
// never run the full set), the task-space set derived from it, and parameter vectors as
// mechanism::Parameters.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mechanism/task_positions.h"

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
struct HardCase {
  mechanism::Linkage linkage;
  mechanism::TaskPositions tasks;
};
inline HardCase hard_case(int number) {
  std::ifstream in(std::string(SIXBAR_SOURCE_DIR) + "/bench/synthesis/cases/hard-conditioned-40.jsonl");
  std::string line;
  for (int k = 0; k <= number; ++k) std::getline(in, line);
  const nlohmann::json j = nlohmann::json::parse(line);
  auto joint = [&](const char* name) { return Complex(j["linkage"][name][0], j["linkage"][name][1]); };
  HardCase c;
  c.linkage = {joint("C"), joint("D"), joint("F"), joint("G"), joint("H")};
  for (int i = 0; i < mechanism::kTaskPositions; ++i) c.tasks.phi[i] = j["phi"][i], c.tasks.psi[i] = j["psi"][i];
  return c;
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
  for (const auto& s : result.linkages) {
    const auto& l = s.linkage;
    best = std::min(best, std::max({std::abs(l.C - linkage.C), std::abs(l.D - linkage.D), std::abs(l.F - linkage.F),
                                    std::abs(l.G - linkage.G), std::abs(l.H - linkage.H)}));
  }
  return best;
}

}  // namespace sixbar::synthesis::testing
