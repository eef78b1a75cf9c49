#pragma once
// The rank order of design candidates (docs/candidates.md, "Rank order"): usable generators first, then
// by how much of the task they achieve.
#include <cstddef>
#include <string>
#include <vector>

#include "candidates/candidate_analysis.h"

namespace sixbar::candidates {

struct RankingOptions {
  // Both transmission angles must stay at least this far from 0 and 180 degrees for every tier above
  // poor_transmission. A degree above the device's packaging minimum (20 degrees, docs/device.md), whose
  // check turn samples the crank angles differently.
  double min_transmission_margin = 0.366;  // radians (21 degrees)
  std::string validate() const;
};

enum class Tier {
  usable = 0,             // crank turns fully, all 11 task positions in order on the working branch, no
                          // defect, transmission margin kept
  working_k = 1,          // crank turns fully, the best k on the working branch, transmission margin kept
  fully_rotating = 2,     // crank turns fully, transmission margin kept, the best k on another branch
  poor_transmission = 3,  // crank turns fully, but a dyad comes within the margin of a lock
  not_rotating = 4,       // the working branch ends at turning points
  not_analysed = 5,       // degenerate
};

const char* tier_name(Tier tier);
Tier tier_of(const CandidateMetrics& m, const RankingOptions& options = {});

// Within a tier: usable ones by structural error (smallest first); the others by k (largest first), then
// structural error, then transmission margin (largest first). Ties keep the input order.
bool rank_before(const CandidateMetrics& a, const CandidateMetrics& b, const RankingOptions& options = {});

// Indices into `metrics` in rank order.
std::vector<std::size_t> rank_candidates(const std::vector<CandidateMetrics>& metrics, const RankingOptions& options = {});

}  // namespace sixbar::candidates
