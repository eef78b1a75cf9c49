#include "candidates/candidate_set.h"

#include <random>

#include <gtest/gtest.h>

#include "support/planting.h"
#include "mechanism/symmetry.h"
#include "support/planted_cases.h"

namespace sixbar::candidates {
namespace {

using mechanism::joint_distance;

mechanism::Linkage swapped(const mechanism::Linkage& L) {
  return mechanism::linkage_from_unknowns(mechanism::sigma(L.unknowns()));
}

TEST(CandidateSet, RemovesTheRedundantSwapAndAddsTheMissingCognate) {
  std::mt19937_64 rng(7);
  const mechanism::Linkage L = mechanism::random_linkage(rng);
  const auto triple = mechanism::cognates(L);
  // The synthesis returned L in both labellings and one cognate in the swapped labelling only.
  const std::vector<mechanism::Linkage> solutions = {L, swapped(L), swapped(triple[1])};
  const CandidateSet set = design_candidates(solutions);
  ASSERT_EQ(set.candidates.size(), 3u);
  EXPECT_EQ(set.linkage_solutions, 3u);
  EXPECT_EQ(set.redundant_removed, 1u);
  EXPECT_EQ(set.cognates_added, 1u);
  EXPECT_LT(joint_distance(set.candidates[0].linkage, L), 1e-15);
  EXPECT_EQ(set.candidates[0].source, CandidateSource::synthesized);
  EXPECT_LT(joint_distance(set.candidates[1].linkage, swapped(triple[1])), 1e-15);
  EXPECT_EQ(set.candidates[1].source, CandidateSource::synthesized);
  EXPECT_LT(joint_distance(set.candidates[2].linkage, triple[2]), 1e-12);
  EXPECT_EQ(set.candidates[2].source, CandidateSource::cognate);
}

TEST(CandidateSet, KeepsDistinctTriplesApartInSynthesisOrder) {
  std::mt19937_64 rng(11);
  std::vector<mechanism::Linkage> solutions;
  for (int i = 0; i < 5; ++i) solutions.push_back(mechanism::random_linkage(rng));
  solutions.push_back(swapped(solutions[2]));
  const CandidateSet set = design_candidates(solutions);
  EXPECT_EQ(set.triples(), 5u);
  EXPECT_EQ(set.redundant_removed, 1u);
  EXPECT_EQ(set.cognates_added, 10u);
  for (std::size_t t = 0; t < 5; ++t) {
    EXPECT_LT(joint_distance(set.candidates[3 * t].linkage, solutions[t]), 1e-15);
    for (int m = 0; m < 3; ++m) EXPECT_EQ(set.candidates[3 * t + m].triple, t);
  }
}

TEST(CandidateSet, AWholeOrbitGivesThreeSynthesizedCandidates) {
  std::mt19937_64 rng(3);
  const mechanism::Linkage L = mechanism::random_linkage(rng);
  std::vector<mechanism::Linkage> solutions;
  for (const auto& x : mechanism::orbit(L.unknowns())) solutions.push_back(mechanism::linkage_from_unknowns(x));
  const CandidateSet set = design_candidates(solutions);
  EXPECT_EQ(set.candidates.size(), 3u);
  EXPECT_EQ(set.redundant_removed, 3u);
  EXPECT_EQ(set.cognates_added, 0u);
}

}  // namespace
}  // namespace sixbar::candidates
