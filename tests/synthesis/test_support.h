#pragma once
// Shared helpers of the synthesis tests: a small generic set (monodromy stopped after a few orbits; tests
// never run the full set) and parameter vectors as mechanism::Parameters.
#include <algorithm>
#include <vector>

#include "synthesis/generic_set.h"

namespace sixbar::synthesis::testing {

inline GenericSet small_generic_set(std::size_t orbits) {
  GenericSetOptions options;
  options.threads = 2;
  options.seed = 7;
  options.target_orbits = orbits;
  return compute_generic_set(options);
}

inline mechanism::Parameters as_parameters(const std::vector<Complex>& p) {
  mechanism::Parameters out;
  std::copy(p.begin(), p.end(), out.begin());
  return out;
}

}  // namespace sixbar::synthesis::testing
