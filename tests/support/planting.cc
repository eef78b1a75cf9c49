#include "support/planting.h"

namespace sixbar::mechanism {

Linkage random_linkage(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto in_box = [&](double x0, double x1, double y0, double y1) {
    return Complex(x0 + (x1 - x0) * unit(rng), y0 + (y1 - y0) * unit(rng));
  };
  while (true) {
    Linkage l;
    l.C = std::polar(0.1 + 0.35 * unit(rng), 2 * 3.141592653589793 * unit(rng));
    l.D = in_box(-0.5, 2.0, -1.0, 1.5);
    l.F = in_box(-0.5, 2.0, -1.0, 1.5);
    l.G = in_box(-1.0, 2.0, -1.0, 2.0);
    l.H = in_box(-1.0, 2.0, -1.0, 2.0);
    if (degeneracy(l, 0.05).empty()) return l;
  }
}

std::optional<PlantedTask> plant_task(std::mt19937_64& rng, int max_attempts, const AnalysisOptions& options) {
  for (int attempt = 1; attempt <= max_attempts; ++attempt) {
    PlantedTask planted;
    planted.linkage = random_linkage(rng);
    planted.analysis = analyze_function_generator(planted.linkage, nullptr, nullptr, options);
    if (!planted.analysis.crank_fully_rotates) continue;
    const Branch& w = planted.analysis.turn.branches[planted.analysis.working_branch];
    if (w.turns != 1) continue;
    planted.tasks = task_positions_from_function(
        output_function(planted.linkage, planted.analysis, options.crank_turn.positions));
    planted.attempts = attempt;
    return planted;
  }
  return std::nullopt;
}

}  // namespace sixbar::mechanism
