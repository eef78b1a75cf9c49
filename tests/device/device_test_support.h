#pragma once
// Shared helpers of the device tests: the magpie chain, four planted generators (seeded), and each
// generator's own input-output function from the crank-turn analysis (an independent second method to
// the simulation's continuation).
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <random>

#include "device/packaging.h"
#include "device/simulation.h"
#include "mechanism/crank_turn.h"
#include "mechanism/function_analysis.h"
#include "support/planting.h"

namespace sixbar::device::testing {

inline trajectory::Motion magpie_chain_motion() {
  trajectory::Motion m;
  m.chain = {1.8, 2.3, 7.6};
  return m;
}

struct PlantedGenerator {
  GeneratorDesign design;
  std::function<double(double)> own;  // psi(phi) on the working branch, from trace_crank_turn
  mechanism::TaskPositions tasks;     // the planted task positions, psi_j = own(2 pi j / 11)
};

// Generator for joint j from plant_task with seed 100 + j, with phi_start and psi_start chosen per joint.
inline PlantedGenerator planted_generator(Joint j) {
  std::mt19937_64 rng(100 + static_cast<unsigned>(j));
  const std::optional<mechanism::PlantedTask> planted = mechanism::plant_task(rng);
  PlantedGenerator g;
  if (!planted) return g;
  const int i = static_cast<int>(j);
  g.design.joint = j;
  g.design.linkage = planted->linkage;
  g.design.phi_start = 0.4 + 1.3 * i;
  g.design.psi_start = -0.6 + 0.35 * i;
  g.own = mechanism::output_function(planted->linkage, planted->analysis);
  g.tasks = planted->tasks;
  return g;
}

// The joint function the planted generator produces exactly: f(theta) = psi_start + psi(theta - phi_start).
inline std::function<double(double)> exact_function(const PlantedGenerator& g) {
  return [g](double theta) { return g.design.psi_start + g.own(theta - g.design.phi_start); };
}

}  // namespace sixbar::device::testing
