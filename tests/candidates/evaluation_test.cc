#include "candidates/evaluation.h"

#include <random>

#include <gtest/gtest.h>

#include "candidates_test_support.h"
#include "mechanism/symmetry.h"
#include "mechanism/synthesis_system.h"

namespace sixbar::candidates {
namespace {

mechanism::Linkage swapped(const mechanism::Linkage& L) {
  return mechanism::linkage_from_unknowns(mechanism::sigma(L.unknowns()));
}

TEST(Evaluation, APlantedLinkageComesBackFirstWithItsCognates) {
  const auto d = testing::planted_design(2026);
  ASSERT_LT(d.fit_rms, 1e-9);
  // The planted linkage in both labellings, and linkages of other tasks around it.
  std::vector<mechanism::Linkage> physical = {swapped(d.linkage)};
  std::mt19937_64 rng(5);
  for (int i = 0; i < 8; ++i) physical.push_back(mechanism::random_linkage(rng));
  physical.push_back(d.linkage);
  EvaluationOptions options;
  options.batch.threads = 2;
  const Evaluation e = evaluate_candidates(physical, d.spec, options);
  EXPECT_EQ(e.set.redundant_removed, 1u);
  EXPECT_EQ(e.table4.design_candidates, 27u);
  const Candidate& best = e.best();
  EXPECT_EQ(best.triple, 0u);  // the planted linkage's triple (its swap was the first solution)
  const CandidateMetrics& m = e.best_metrics();
  EXPECT_EQ(m.k, 11);
  EXPECT_TRUE(m.crank_fully_rotates);
  EXPECT_TRUE(m.k_on_working_branch);
  EXPECT_LT(m.structural_error, 1e-7);
  // The three members of the triple: one synthesized, two cognates added, the same psi(phi).
  int cognates = 0;
  for (int member = 0; member < 3; ++member) {
    const auto& c = e.set.candidates[static_cast<std::size_t>(member)];
    const auto& cm = e.metrics[static_cast<std::size_t>(member)];
    cognates += c.source == CandidateSource::cognate;
    EXPECT_EQ(cm.k, 11);
    EXPECT_EQ(cm.crank_fully_rotates, m.crank_fully_rotates);
    EXPECT_NEAR(cm.structural_error, m.structural_error, 1e-7);
    EXPECT_LT(mechanism::relative_residual(c.linkage.unknowns(), mechanism::task_parameters(d.spec.tasks)), 1e-10);
  }
  EXPECT_EQ(cognates, 2);
  // Those of the three whose dyads keep away from a lock are ranked above every linkage of other tasks.
  std::size_t kept = 0;
  for (int member = 0; member < 3; ++member)
    kept += tier_of(e.metrics[static_cast<std::size_t>(member)]) != Tier::poor_transmission;
  ASSERT_GE(kept, 1u);
  for (std::size_t r = 0; r < kept; ++r) EXPECT_EQ(e.set.candidates[e.ranked[r]].triple, 0u);
}

TEST(Evaluation, Table4CountsAgreeWithOneLinkageAtATime) {
  const auto d = testing::planted_design(99);
  std::vector<mechanism::Linkage> physical = {d.linkage};
  std::mt19937_64 rng(17);
  for (int i = 0; i < 12; ++i) physical.push_back(mechanism::random_linkage(rng));
  EvaluationOptions options;
  options.batch.threads = 2;
  const Evaluation e = evaluate_candidates(physical, d.spec, options);
  // The same counts from the single-linkage analysis, one candidate after another.
  Table4 single;
  const mechanism::TargetFunction target{[&](double phi) { return d.spec.target.value(phi); }, d.spec.phi_start};
  for (const auto& c : e.set.candidates) {
    const auto a = mechanism::analyze_function_generator(c.linkage, &d.spec.tasks, &target);
    if (a.task_points_reached >= 6) ++single.k_points(a.task_points_reached);
    single.fully_rotating += a.crank_fully_rotates;
  }
  EXPECT_EQ(e.table4.points, single.points);
  EXPECT_EQ(e.table4.fully_rotating, single.fully_rotating);
  EXPECT_GE(e.table4.k_points(11), 3u);  // the planted triple
  EXPECT_EQ(e.table4.linkage_solutions, physical.size());
}

TEST(Evaluation, LinkagesOfOtherTasksAreCountedOffTask) {
  const auto d = testing::planted_design(2026);
  const auto other = testing::planted_design(77);
  EXPECT_EQ(count_off_task({d.linkage}, d.spec.tasks), 0u);
  EXPECT_EQ(count_off_task({d.linkage, other.linkage}, other.spec.tasks), 1u);
}

}  // namespace
}  // namespace sixbar::candidates
