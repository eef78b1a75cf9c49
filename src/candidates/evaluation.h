#pragma once
// One synthesis's physical linkages turned into ranked, analysed design candidates with their Table 4
// counts: design_candidates, analyze_candidates, rank_candidates and count_table4 in sequence.
#include <vector>

#include "candidates/candidate_analysis.h"
#include "candidates/candidate_set.h"
#include "candidates/ranking.h"
#include "candidates/table4.h"

namespace sixbar::candidates {

struct EvaluationOptions {
  CandidateOptions candidates;
  BatchOptions batch;
  RankingOptions ranking;
  std::string validate() const;
};

struct Evaluation {
  CandidateSet set;
  std::vector<CandidateMetrics> metrics;  // metrics[i] of set.candidates[i]
  std::vector<std::size_t> ranked;        // indices in rank order
  Table4 table4;                          // analysis_seconds filled in; synthesis_seconds left to the caller
  const Candidate& best() const { return set.candidates.at(ranked.at(0)); }
  const CandidateMetrics& best_metrics() const { return metrics.at(ranked.at(0)); }
};

Evaluation evaluate_candidates(const std::vector<mechanism::Linkage>& physical, const TaskSpec& spec,
                               const EvaluationOptions& options = {});

// How well linkages solve the synthesis equations of `tasks`: the number whose relative residual
// (mechanism::relative_residual) is above `tolerance`. A synthesis of other task positions fails nearly all.
std::size_t count_off_task(const std::vector<mechanism::Linkage>& linkages, const mechanism::TaskPositions& tasks,
                           double tolerance = 1e-6);

}  // namespace sixbar::candidates
