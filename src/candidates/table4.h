#pragma once
// The rows of the paper's Table 4 for one synthesis, counted as the paper counts them (§8): linkage
// solutions (physical, each labelling), design candidates (after removing redundant pairs and adding
// missing cognates), k-point mechanisms for k = 11 .. 6, and the times.
#include <array>
#include <vector>

#include "candidates/candidate_analysis.h"
#include "candidates/candidate_set.h"

namespace sixbar::candidates {

struct Table4 {
  std::size_t linkage_solutions = 0;
  std::size_t design_candidates = 0;
  // points[11 - k] for k = 11 .. 6: candidates whose best k (task positions on one branch, in order, with
  // no singular configuration between them) is exactly k.
  std::array<std::size_t, 6> points{};
  std::size_t fully_rotating = 0;  // candidates whose crank turns fully on the working branch
  double synthesis_seconds = 0, analysis_seconds = 0;
  std::size_t& k_points(int k) { return points[static_cast<std::size_t>(11 - k)]; }
  std::size_t k_points(int k) const { return points[static_cast<std::size_t>(11 - k)]; }
};

Table4 count_table4(const CandidateSet& set, const std::vector<CandidateMetrics>& metrics);

}  // namespace sixbar::candidates
