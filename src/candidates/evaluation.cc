#include "candidates/evaluation.h"

#include <chrono>
#include <stdexcept>

#include "mechanism/synthesis_system.h"
#include "mechanism/task_positions.h"

namespace sixbar::candidates {

std::string EvaluationOptions::validate() const {
  for (const std::string& why : {candidates.validate(), batch.validate(), ranking.validate()})
    if (!why.empty()) return why;
  return {};
}

Evaluation evaluate_candidates(const std::vector<mechanism::Linkage>& physical, const TaskSpec& spec,
                               const EvaluationOptions& options) {
  if (const std::string why = options.validate(); !why.empty()) throw std::invalid_argument(why);
  const auto start = std::chrono::steady_clock::now();
  Evaluation e;
  e.set = design_candidates(physical, options.candidates);
  e.metrics = analyze_candidates(e.set, spec, options.batch);
  e.ranked = rank_candidates(e.metrics, options.ranking);
  e.table4 = count_table4(e.set, e.metrics);
  e.table4.analysis_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return e;
}

std::size_t count_off_task(const std::vector<mechanism::Linkage>& linkages, const mechanism::TaskPositions& tasks,
                           double tolerance) {
  const mechanism::Parameters p = mechanism::task_parameters(tasks);
  std::size_t off = 0;
  for (const auto& L : linkages) off += !(mechanism::relative_residual(L.unknowns(), p) <= tolerance);
  return off;
}

}  // namespace sixbar::candidates
