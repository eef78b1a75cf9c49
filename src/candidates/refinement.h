#pragma once
// Beyond the paper: refinement of a chosen generator by moving its 11 task positions along the target
// function and following the linkage by continuation (Newton from the previous solution in small steps of
// the task parameters), so that the structural error over the whole turn goes down. No new synthesis: the
// linkage stays an exact solution of its (moved) task positions, which stay on the target.
#include <string>

#include "candidates/candidate_analysis.h"
#include "candidates/ranking.h"
#include "candidates/task_selection.h"

namespace sixbar::candidates {

struct RefinementOptions {
  int max_rounds = 12;          // sweeps over the 10 free crank angles (and phi_start)
  double initial_step = 0.04;   // radians: the first move of one crank angle
  double min_step = 2e-3;       // stop when the step has halved below this
  int substeps = 4;             // continuation steps from the old task parameters to the new
  RankingOptions ranking;       // a move is kept only if the generator stays in its tier or better
  mechanism::AnalysisOptions analysis;
  std::string validate() const;
};

struct RefinementResult {
  mechanism::Linkage linkage;
  TaskSpec spec;
  CandidateMetrics before, after;
  int moves_tried = 0, moves_kept = 0;
};

RefinementResult refine_generator(const mechanism::Linkage& linkage, const TaskSpec& spec,
                                  const RefinementOptions& options = {});

// The linkage followed from `from`'s task positions to `to`'s by Newton continuation; false when Newton
// fails, or the result is not a physical, non-degenerate linkage.
bool follow_linkage(const mechanism::Linkage& linkage, const mechanism::TaskPositions& from,
                    const mechanism::TaskPositions& to, int substeps, mechanism::Linkage* out);

}  // namespace sixbar::candidates
