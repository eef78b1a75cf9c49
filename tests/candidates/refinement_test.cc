// candidates::refine_generator: a planted linkage moved off its target comes back to it; the refined
// linkage is an exact solution of the synthesis at the positions where it meets the target; no step gives
// up the crank's full turn or the transmission margin.
#include "candidates/refinement.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "candidates/candidate_analysis.h"
#include "candidates_test_support.h"
#include "mechanism/synthesis_system.h"
#include "mechanism/task_positions.h"

namespace sixbar::candidates {
namespace {

mechanism::Linkage moved_off(mechanism::Linkage L, double by) {
  L.C += mechanism::Complex(by, -by);
  L.D += mechanism::Complex(-by, 0.5 * by);
  L.G += mechanism::Complex(0.5 * by, by);
  return L;
}

TEST(Refinement, APlantedLinkageMovedOffItsTargetComesBack) {
  const auto d = testing::planted_design(19);  // a seed whose linkage keeps both transmission angles in 30-150 deg
  const mechanism::Linkage start = moved_off(d.linkage, 3e-3);
  RefinementOptions o;
  o.threads = 2;
  const RefinedGenerator r = refine_generator(start, d.spec, o);
  ASSERT_TRUE(r.improved());
  EXPECT_GT(r.before.structural_error, 1e-3);
  // The planted linkage generates the target to the fit's accuracy: refinement gets there (or below).
  EXPECT_LT(r.after.structural_error, 1e-6) << "before " << r.before.structural_error;
  // Not the planted coordinates themselves: psi(phi) barely moves along some directions of the ten (the
  // conditioning of 11-point solutions, docs/candidates.md), so another linkage may match as closely.
  EXPECT_GT(r.iterations, 0);
}

// A linkage that cannot meet the target everywhere: the refined one meets it where the error changes
// sign, and at eleven of those points it solves the synthesis equations exactly.
TEST(Refinement, TheRefinedLinkageSolvesTheSynthesisAtTheMeetingPoints) {
  auto d = testing::planted_design(42);
  // Another function: the planted one with low harmonics changed, which the linkage can follow in part, and
  // a sixth one added, which it cannot: the error left oscillates about zero and meets it at least 12 times.
  trajectory::FourierSeries f = d.spec.target;
  std::vector<double> a = f.a(), b = f.b();
  a[1] += 0.004;
  b[2] -= 0.003;
  b[5] += 0.002;
  d.spec.target = trajectory::FourierSeries(f.constant(), a, b);
  d.spec.psi_start = d.spec.target.value(d.spec.phi_start);
  RefinementOptions o;
  o.threads = 2;
  const RefinedGenerator r = refine_generator(d.linkage, d.spec, o);
  ASSERT_TRUE(r.improved());
  EXPECT_LT(r.after.structural_error, 0.8 * r.before.structural_error);
  EXPECT_GE(r.after.transmission_margin(), o.min_transmission_margin);
  ASSERT_EQ(r.meet_phi.size(), r.meet_psi.size());
  ASSERT_GE(r.meet_phi.size(), std::size_t(mechanism::kTaskPositions)) << "a best fit crosses its target often";
  EXPECT_EQ(r.meet_phi[0], 0.0);
  mechanism::TaskPositions tasks;
  for (int j = 0; j < mechanism::kTaskPositions; ++j) {
    tasks.phi[j] = r.meet_phi[std::size_t(j)];
    tasks.psi[j] = r.meet_psi[std::size_t(j)];
    if (j > 0) {
      EXPECT_GT(tasks.phi[j], tasks.phi[j - 1]);
    }
    const double target = d.spec.target.value(r.phi_start + tasks.phi[j]) - d.spec.target.value(r.phi_start);
    EXPECT_NEAR(tasks.psi[j], target, 1e-12);
  }
  EXPECT_LT(mechanism::relative_residual(r.linkage.unknowns(), mechanism::task_parameters(tasks)), 1e-9);
  // And the analysis of that task finds all eleven in order on a fully rotating working branch.
  TaskSpec moved = d.spec;
  moved.phi_start = r.phi_start;
  moved.psi_start = r.psi_start;
  moved.tasks = tasks;
  const CandidateMetrics m = analyze_candidate(r.linkage, moved);
  EXPECT_TRUE(m.crank_fully_rotates);
  EXPECT_EQ(m.k, 11);
  EXPECT_TRUE(m.k_on_working_branch);
  EXPECT_NEAR(m.structural_error, r.after.structural_error, 1e-9);
}

TEST(Refinement, AStartBelowTheTransmissionMarginIsLeftAsItIs) {
  const auto d = testing::planted_design(2026);
  RefinementOptions o;
  o.min_transmission_margin = 1.5;  // no linkage keeps both angles within 4 degrees of 90
  const RefinedGenerator r = refine_generator(moved_off(d.linkage, 3e-3), d.spec, o);
  EXPECT_FALSE(r.improved());
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.after.structural_error, r.before.structural_error);
}

TEST(Refinement, OptionsOutOfRangeAreRefused) {
  RefinementOptions o;
  o.samples = 4;
  EXPECT_NE(o.validate().find("samples"), std::string::npos);
  o = {};
  o.max_link_length_ratio_growth = 0.5;
  EXPECT_NE(o.validate(), "");
  const auto d = testing::planted_design(2026);
  EXPECT_THROW(refine_generator(d.linkage, d.spec, o), std::invalid_argument);
}

}  // namespace
}  // namespace sixbar::candidates
