#pragma once
// A start pair for the generic Stephenson II system (docs/equations.md §7): a random complex x0 and parameters
// that make it a solution. Each E_j involves only (Q_j, S_j, Qb_j, Sb_j) and
// is a cubic in Sb_j (Delta_j and N_j are affine in it, Nb_j quadratic), so Q_j, S_j, Qb_j are drawn and
// Sb_j is a root of that cubic.
#include <cstdint>
#include <random>
#include <vector>

#include "homotopy/system.h"

namespace sixbar::synthesis {

struct StartPair {
  std::vector<homotopy::Complex> x;           // 10 unknowns
  std::vector<homotopy::Complex> parameters;  // 40 parameters, order of mechanism::SynthesisSystem
};

// Random complex parameters near the unit circle (|log|z|| ~ 0.2), the region the real tasks live on.
std::vector<homotopy::Complex> random_stephenson_parameters(std::mt19937_64& rng);

StartPair random_start_pair(std::uint64_t seed);

}  // namespace sixbar::synthesis
