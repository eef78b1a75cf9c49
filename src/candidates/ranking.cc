#include "candidates/ranking.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace sixbar::candidates {

const char* tier_name(Tier tier) {
  switch (tier) {
    case Tier::usable: return "usable";
    case Tier::working_k: return "working_branch";
    case Tier::fully_rotating: return "fully_rotating";
    case Tier::poor_transmission: return "poor_transmission";
    case Tier::not_rotating: return "not_rotating";
    case Tier::not_analysed: break;
  }
  return "not_analysed";
}

std::string RankingOptions::validate() const {
  if (!(min_transmission_margin >= 0 && min_transmission_margin < 1.5708)) return "the transmission margin must lie in [0, pi/2)";
  return {};
}

Tier tier_of(const CandidateMetrics& m, const RankingOptions& options) {
  if (!m.analysed) return Tier::not_analysed;
  if (!m.crank_fully_rotates) return Tier::not_rotating;
  if (m.transmission_margin() < options.min_transmission_margin) return Tier::poor_transmission;
  if (!m.k_on_working_branch) return Tier::fully_rotating;
  const bool no_defect = !m.defects.circuit && !m.defects.branch && !m.defects.order && m.defects.unreached == 0;
  return m.k == 11 && no_defect ? Tier::usable : Tier::working_k;
}

bool rank_before(const CandidateMetrics& a, const CandidateMetrics& b, const RankingOptions& options) {
  const Tier ta = tier_of(a, options), tb = tier_of(b, options);
  if (ta != tb) return ta < tb;
  if (ta != Tier::usable && a.k != b.k) return a.k > b.k;
  if (a.structural_error != b.structural_error) return a.structural_error < b.structural_error;
  return a.transmission_margin() > b.transmission_margin();
}

std::vector<std::size_t> rank_candidates(const std::vector<CandidateMetrics>& metrics, const RankingOptions& options) {
  if (const std::string why = options.validate(); !why.empty()) throw std::invalid_argument(why);
  std::vector<std::size_t> order(metrics.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return rank_before(metrics[a], metrics[b], options); });
  return order;
}

}  // namespace sixbar::candidates
