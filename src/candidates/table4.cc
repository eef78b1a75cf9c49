#include "candidates/table4.h"

#include <stdexcept>

namespace sixbar::candidates {

Table4 count_table4(const CandidateSet& set, const std::vector<CandidateMetrics>& metrics) {
  if (metrics.size() != set.candidates.size()) throw std::invalid_argument("one metrics entry per candidate expected");
  Table4 t;
  t.linkage_solutions = set.linkage_solutions;
  t.design_candidates = set.candidates.size();
  for (const auto& m : metrics) {
    if (!m.analysed) continue;
    if (m.k >= 6 && m.k <= 11) ++t.k_points(m.k);
    if (m.crank_fully_rotates) ++t.fully_rotating;
  }
  return t;
}

}  // namespace sixbar::candidates
