#pragma once
// The rank order of design candidates (docs/candidates.md, "Rank order"): usable generators first, then
// by how much of the task they achieve.
#include <cstddef>
#include <string>
#include <vector>

#include "candidates/candidate_analysis.h"

namespace sixbar::candidates {

struct RankingOptions {
  // A candidate is usable when its crank turns fully, the working branch carries all 11 task positions in
  // order, no defect, and both transmission angles stay at least this far from 0 and 180 degrees.
  double min_transmission_margin = 0.35;  // radians (20 degrees)
  std::string validate() const;
};

enum class Tier {
  usable = 0,            // the definition above
  working_k = 1,         // crank turns fully and the best k is on the working branch, but not usable
  fully_rotating = 2,    // crank turns fully, the best k on another branch
  not_rotating = 3,      // the working branch ends at turning points
  not_analysed = 4,      // degenerate
};

const char* tier_name(Tier tier);
Tier tier_of(const CandidateMetrics& m, const RankingOptions& options = {});

// Within a tier: usable ones by structural error (smallest first); the others by k (largest first), then
// structural error, then transmission margin (largest first). Ties keep the input order.
bool rank_before(const CandidateMetrics& a, const CandidateMetrics& b, const RankingOptions& options = {});

// Indices into `metrics` in rank order.
std::vector<std::size_t> rank_candidates(const std::vector<CandidateMetrics>& metrics, const RankingOptions& options = {});

}  // namespace sixbar::candidates
