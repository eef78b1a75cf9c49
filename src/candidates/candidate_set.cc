#include "candidates/candidate_set.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "mechanism/symmetry.h"

namespace sixbar::candidates {

namespace {

double relative_distance(const mechanism::Unknowns& a, const mechanism::Unknowns& b) {
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    worst = std::max(worst, std::abs(a[k] - b[k]) / (1 + std::abs(a[k]) + std::abs(b[k])));
  return worst;
}

// Solutions grouped by cognate triple: the orbit's canonical member is the same for all six members.
std::vector<std::vector<std::size_t>> group_by_triple(const std::vector<mechanism::Linkage>& solutions,
                                                      double tolerance) {
  std::vector<mechanism::Unknowns> keys(solutions.size());
  for (std::size_t i = 0; i < solutions.size(); ++i) keys[i] = mechanism::canonical(solutions[i].unknowns(), tolerance);
  std::vector<std::size_t> order(solutions.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return mechanism::canonical_less(keys[a], keys[b], tolerance);
  });
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i : order) {
    if (!groups.empty() && relative_distance(keys[groups.back().front()], keys[i]) <= tolerance)
      groups.back().push_back(i);
    else
      groups.push_back({i});
  }
  // Input order of each group's first solution, so that the candidates follow the synthesis's order.
  std::sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) {
    return *std::min_element(a.begin(), a.end()) < *std::min_element(b.begin(), b.end());
  });
  for (auto& g : groups) std::sort(g.begin(), g.end());
  return groups;
}

}  // namespace

const char* source_name(CandidateSource source) {
  return source == CandidateSource::synthesized ? "synthesized" : "cognate";
}

std::string CandidateOptions::validate() const {
  if (!(tolerance > 0 && tolerance < 1e-2)) return "tolerance must lie in (0, 1e-2)";
  return {};
}

CandidateSet design_candidates(const std::vector<mechanism::Linkage>& solutions, const CandidateOptions& options) {
  if (const std::string why = options.validate(); !why.empty()) throw std::invalid_argument(why);
  CandidateSet set;
  set.linkage_solutions = solutions.size();
  for (const auto& group : group_by_triple(solutions, options.tolerance)) {
    const mechanism::Orbit orbit = mechanism::orbit(solutions[group.front()].unknowns());
    std::array<int, 3> found{-1, -1, -1};  // the first solution of each geometry, by index
    for (std::size_t i : group) {
      const mechanism::Unknowns x = solutions[i].unknowns();
      int nearest = 0;
      double best = relative_distance(x, orbit[0]);
      for (int m = 1; m < mechanism::kOrbitSize; ++m)
        if (const double d = relative_distance(x, orbit[m]); d < best) best = d, nearest = m;
      int& slot = found[static_cast<std::size_t>(nearest % 3)];
      if (slot < 0) slot = static_cast<int>(i);
      else ++set.redundant_removed;
    }
    const std::size_t triple = set.triples();
    for (int g = 0; g < 3; ++g) {
      Candidate c;
      c.triple = triple;
      c.member = g;
      if (found[g] >= 0) {
        c.linkage = solutions[static_cast<std::size_t>(found[g])];
      } else {
        c.linkage = mechanism::linkage_from_unknowns(orbit[static_cast<std::size_t>(g)]);
        c.source = CandidateSource::cognate;
        ++set.cognates_added;
      }
      set.candidates.push_back(c);
    }
  }
  return set;
}

}  // namespace sixbar::candidates
