#include "support/validation/nine_point_solve.h"

#include <gtest/gtest.h>

#include "support/validation/fourbar_cognates.h"
#include "support/validation/fourbar_nine_point.h"

namespace sixbar::validation {
namespace {

// Wampler, Morgan & Sommese (1992): 8652 nonsingular solutions, 1442 orbits of the order-6 group. Every
// expanded solution is a root of the standard form (Newton confirms it), none is repeated, and the set is
// closed under all six maps.
TEST(NinePointMonodromy, FindsAll1442OrbitsAnd8652VerifiedSolutions) {
  NinePointSolveOptions options;
  options.form = NinePointForm::eliminated;
  options.seed = 1;
  options.threads = 2;
  // No time budget: it made the result depend on the machine's speed (under the sanitizers, beside other
  // work, the run passed 120 s); ctest's timeout is the safety net. The run takes 10-20 s on 2 cores.
  const NinePointSolveResult r = solve_nine_point(options);
  EXPECT_EQ(r.monodromy.status, homotopy::MonodromyStatus::saturated);
  EXPECT_EQ(r.monodromy.group_order, 6);
  EXPECT_EQ(r.monodromy.orbits, 1442u);
  const NinePointVerification& v = r.verification;
  EXPECT_EQ(v.solutions, kNinePointSolutions);
  EXPECT_EQ(v.duplicates, 0u);
  EXPECT_EQ(v.undefined, 0u);
  EXPECT_EQ(v.bad_residual, 0u) << "largest correction " << v.max_correction << ", residual after Newton "
                                << v.max_refined_residual;
  EXPECT_EQ(v.not_closed, 0u);
  EXPECT_TRUE(v.passed());
  EXPECT_LT(v.max_refined_residual, 1e-12);
}

// The checks catch what they are meant to, on one orbit: it passes as a set of 6; entered twice (as another
// member's representative) it gives 6 duplicates; perturbed it is not a set of roots.
TEST(NinePointVerification, ReportsDuplicatesAndNonRoots) {
  const NinePointStartPair start = random_nine_point_start_pair(3);
  std::vector<Complex> reps(start.x.begin(), start.x.begin() + kDyadUnknowns);
  const NinePointVerification one = verify_nine_point_set(NinePointForm::eliminated, reps, start.parameters);
  EXPECT_TRUE(one.passed(6));
  EXPECT_EQ(one.closure, 6u);

  std::vector<Complex> orbit(6 * kDyadUnknowns);
  ASSERT_TRUE(CognateGroupAction().orbit(reps.data(), orbit.data()));
  std::vector<Complex> twice = reps;
  twice.insert(twice.end(), orbit.begin() + kDyadUnknowns, orbit.begin() + 2 * kDyadUnknowns);
  const NinePointVerification v = verify_nine_point_set(NinePointForm::eliminated, twice, start.parameters);
  EXPECT_EQ(v.duplicates, 6u);
  EXPECT_EQ(v.solutions, 6u);
  EXPECT_FALSE(v.passed(6));

  std::vector<Complex> perturbed = reps;
  perturbed[kX] *= 1.001;
  const NinePointVerification off = verify_nine_point_set(NinePointForm::eliminated, perturbed, start.parameters);
  EXPECT_EQ(off.bad_residual, 6u);
  EXPECT_FALSE(off.passed(6));

  // The standard form with the swap: one swap orbit is not closed under the cognates, and its closure is
  // the whole orbit of 6.
  const NinePointVerification half = verify_nine_point_set(NinePointForm::standard, start.x, start.parameters);
  EXPECT_EQ(half.solutions, 2u);
  EXPECT_EQ(half.not_closed, 8u);
  EXPECT_EQ(half.closure, 6u);
}

}  // namespace
}  // namespace sixbar::validation
