#pragma once
// The stages of `sixbar design` (docs/design.md), each a function from typed inputs to its files in
// DIR/<stage>/ and its typed result, reused when DIR/stages.json records the same inputs.
#include <cstdint>
#include <string>

#include "candidates/generator_search.h"

namespace sixbar::app {

struct DesignFlags {
  std::string motion, out = "out/design", budget = "10m";
  int sets = 2, threads = 0, steps = 720, refine = candidates::kRefineCandidates;
  std::uint64_t seed = 1;
  double tolerance = 0.02;
  bool progress = true;
};

void run_design(const DesignFlags& flags);

}  // namespace sixbar::app
