#include "candidates/generator_search.h"

#include <random>

#include <gtest/gtest.h>

#include "candidates_test_support.h"
#include "mechanism/synthesis_system.h"

namespace sixbar::candidates {
namespace {

// A synthesizer that knows one answer: the planted linkage, returned when the task positions asked for are
// its own (to the fit's accuracy), among linkages of no task at all.
Synthesizer planted_synthesizer(const testing::PlantedDesign& d) {
  return [d](const mechanism::TaskPositions& tasks) {
    synthesis::SynthesisResult r;
    double off = 0;
    for (int j = 0; j < mechanism::kTaskPositions; ++j)
      off = std::max({off, std::abs(tasks.phi[j] - d.spec.tasks.phi[j]), std::abs(tasks.psi[j] - d.spec.tasks.psi[j])});
    if (off < 1e-8) r.linkages.push_back({d.linkage});
    std::mt19937_64 rng(3);
    for (int i = 0; i < 4; ++i) r.linkages.push_back({mechanism::random_linkage(rng)});
    return r;
  };
}

TEST(GeneratorSearch, APlantedFunctionGivesAGeneratorAtRoundOff) {
  const auto d = testing::planted_design(2026);
  SearchOptions o;
  o.sets = 3;
  o.tolerance = 1e-6;
  o.threads = 2;
  const SearchResult r = search_generator(trajectory::Joint::B, d.spec.target, planted_synthesizer(d), o);
  ASSERT_TRUE(r.chosen.has_value());
  EXPECT_TRUE(r.chosen->meets_target);
  EXPECT_EQ(r.trials.size(), 1u);  // the first set met the target: the sweep stopped
  EXPECT_EQ(r.chosen->metrics.k, 11);
  EXPECT_LT(r.chosen->metrics.structural_error, 1e-8);
  EXPECT_EQ(r.chosen->joint, trajectory::Joint::B);
  EXPECT_LT(mechanism::relative_residual(r.chosen->linkage.unknowns(), mechanism::task_parameters(r.chosen->spec.tasks)), 1e-10);
}

// A function the planted linkage follows only roughly (low harmonics changed): the sweep's best candidate is
// that linkage, and refinement brings it closer; with --refine 0 the synthesized one stands.
TEST(GeneratorSearch, TheBestCandidatesAreRefinedAndTheNearestIsChosen) {
  auto d = testing::planted_design(42);
  std::vector<double> a = d.spec.target.a(), b = d.spec.target.b();
  a[1] += 0.004;
  b[2] -= 0.003;
  const trajectory::FourierSeries f(d.spec.target.constant(), a, b);
  const Synthesizer always = [&d](const mechanism::TaskPositions&) {
    synthesis::SynthesisResult r;
    r.linkages.push_back({d.linkage});
    std::mt19937_64 rng(3);
    for (int i = 0; i < 4; ++i) r.linkages.push_back({mechanism::random_linkage(rng)});
    return r;
  };
  SearchOptions o;
  o.sets = 1;
  o.threads = 2;
  o.tolerance = 1e-6;
  const SearchResult r = search_generator(trajectory::Joint::C, f, always, o);
  ASSERT_TRUE(r.chosen.has_value());
  ASSERT_TRUE(r.chosen->refined.has_value());
  const RefinedGenerator& g = *r.chosen->refined;
  EXPECT_EQ(g.before.structural_error, r.chosen->metrics.structural_error);
  EXPECT_LT(g.after.structural_error, 0.8 * g.before.structural_error);
  EXPECT_EQ(r.chosen->structural_error(), g.after.structural_error);
  EXPECT_FALSE(r.chosen->meets_target);  // 1e-6 is out of reach for this linkage
  EXPECT_GE(g.after.transmission_margin(), o.evaluation.ranking.min_transmission_margin);
  o.refine_candidates = 0;
  const SearchResult plain = search_generator(trajectory::Joint::C, f, always, o);
  ASSERT_TRUE(plain.chosen.has_value());
  EXPECT_FALSE(plain.chosen->refined.has_value());
  EXPECT_EQ(plain.chosen->structural_error(), plain.chosen->metrics.structural_error);
  EXPECT_NE(choice_signature(o), choice_signature(SearchOptions{}));
}

TEST(GeneratorSearch, SetsAreSeededAndReproducible) {
  EXPECT_EQ(search_selection(0, 1).spacing, Spacing::equal);
  EXPECT_EQ(search_selection(1, 1).spacing, Spacing::arclength);
  EXPECT_EQ(search_selection(0, 9).phi_start, 0.0);
  EXPECT_EQ(search_selection(5, 4).phi_start, search_selection(5, 4).phi_start);
  EXPECT_NE(search_selection(5, 4).phi_start, search_selection(5, 5).phi_start);
  SearchOptions o;
  o.budget_seconds = -1;
  EXPECT_NE(o.validate(), "");
  o.budget_seconds = 10;
  o.tolerance = 0;
  EXPECT_NE(o.validate().find("tolerance"), std::string::npos);
}

}  // namespace
}  // namespace sixbar::candidates
