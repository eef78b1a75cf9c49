#pragma once
// Planted solutions (test support, not the product): random linkages whose crank turns fully, with the 11
// task positions taken from their own motion, so that the linkage is a known solution of its synthesis
// problem (docs/equations.md §8).
#include <optional>
#include <random>

#include "mechanism/function_analysis.h"
#include "mechanism/linkage.h"
#include "mechanism/task_positions.h"

namespace sixbar::mechanism {

// A random, non-degenerate linkage: crank length in [0.1, 0.45], the other joints in a box around AB.
Linkage random_linkage(std::mt19937_64& rng);

struct PlantedTask {
  Linkage linkage;
  TaskPositions tasks;       // from the linkage's own working branch, equally spaced in phi
  FunctionAnalysis analysis;  // of the linkage alone (no tasks)
  int attempts = 0;          // random linkages drawn until one had a fully rotating crank
};

// Draws random linkages until the crank turns fully on the working branch (at most max_attempts), then
// samples its input-output function at phi_j = 2 pi j / 11. Empty when no draw qualified.
std::optional<PlantedTask> plant_task(std::mt19937_64& rng, int max_attempts = 500,
                                      const AnalysisOptions& options = {});

}  // namespace sixbar::mechanism
