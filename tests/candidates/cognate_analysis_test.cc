// The shared analysis of a cognate triple (candidate_analysis.h, cognate_motion.h, motion_extent.h) against
// the identity it rests on and against three independent full analyses.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "candidates/candidate_analysis.h"
#include "candidates/cognate_motion.h"
#include "candidates/motion_extent.h"
#include "candidates/rotation_series.h"
#include "candidates_test_support.h"
#include "support/planting.h"
#include "mechanism/position_analysis.h"
#include "mechanism/symmetry.h"

namespace sixbar::candidates {
namespace {

using mechanism::Complex;
using mechanism::Linkage;

Linkage swapped(const Linkage& L) { return mechanism::linkage_from_unknowns(mechanism::sigma(L.unknowns())); }

double rel(Complex a, Complex b) { return std::abs(a - b) / (1 + std::abs(a) + std::abs(b)); }

TEST(RotationSeries, AgreesWithTheSeriesTermByTerm) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int order : {0, 1, 2, 5, 40, 80}) {
    std::vector<double> a(static_cast<std::size_t>(order)), b(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = u(rng), b[i] = u(rng);
    const trajectory::FourierSeries f(u(rng), a, b);
    for (double phi = -7; phi < 14; phi += 0.173) EXPECT_NEAR(rotation_series_value(f, phi), f.value(phi), 1e-12);
  }
}

// The image of a moved base is the member in a configuration at the same Q and S: C on the crank, D and F
// on the output link turned by S about B, G and H on one rigid coupler, and DG, FH of constant length.
TEST(CognateMotion, TheMapOfAMovedLinkageIsAConfigurationOfTheImage) {
  std::mt19937_64 rng(11);
  int configurations = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Linkage L = mechanism::random_linkage(rng);
    const mechanism::Orbit orbit = mechanism::orbit(L.unknowns());
    for (double phi : {0.3, 1.7, 2.9, 4.4, 5.8}) {
      const Complex Q = std::polar(1.0, phi);
      const mechanism::Positions p = mechanism::solve_positions(L, phi);
      for (int r = 0; r < p.count; ++r) {
        const mechanism::Configuration& c = p.configurations[static_cast<std::size_t>(r)];
        if (!c.is_real) continue;
        ++configurations;
        const Linkage moved = mechanism::moved(L, Q, c.R, c.S);
        for (int g = 0; g < 6; ++g) {
          const Linkage M = mechanism::linkage_from_unknowns(orbit[static_cast<std::size_t>(g)]);
          const Linkage image = CognateMap(L, g)(moved);
          EXPECT_LT(rel(image.C, Q * M.C), 1e-12);
          EXPECT_LT(rel(image.D, Linkage::B + c.S * (M.D - Linkage::B)), 1e-12);
          EXPECT_LT(rel(image.F, Linkage::B + c.S * (M.F - Linkage::B)), 1e-12);
          const Complex R = (image.G - image.C) / (M.G - M.C);
          EXPECT_NEAR(std::abs(R), 1.0, 1e-9);
          EXPECT_LT(rel(image.H, image.C + R * (M.H - M.C)), 1e-9);
          EXPECT_NEAR(std::abs(image.D - image.G), std::abs(M.D - M.G), 1e-9 * (1 + std::abs(M.D - M.G)));
          EXPECT_NEAR(std::abs(image.F - image.H), std::abs(M.F - M.H), 1e-9 * (1 + std::abs(M.F - M.H)));
        }
      }
    }
  }
  EXPECT_GT(configurations, 100);
}

TEST(CognateMotion, FindsTheOrbitElementOfEachMember) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Linkage L = mechanism::random_linkage(rng);
    const mechanism::Orbit orbit = mechanism::orbit(L.unknowns());
    for (int g = 0; g < 6; ++g)
      EXPECT_EQ(orbit_element(L, mechanism::linkage_from_unknowns(orbit[static_cast<std::size_t>(g)]), 1e-8), g);
    EXPECT_EQ(orbit_element(L, mechanism::random_linkage(rng), 1e-8), -1);
  }
}

// With the identity map, the extent over the working branch is the analysis's own, to the last bit.
TEST(MotionExtent, ReproducesTheAnalysisOnItsOwnBranch) {
  std::mt19937_64 rng(21);
  int with_branch = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Linkage L = mechanism::random_linkage(rng);
    const mechanism::FunctionAnalysis a = mechanism::analyze_function_generator(L);
    if (a.working_branch < 0) continue;
    ++with_branch;
    const mechanism::Branch& w = a.turn.branches[static_cast<std::size_t>(a.working_branch)];
    MotionExtent e;
    for (std::size_t k = 0; k < w.phi.size(); ++k)
      e.add(mechanism::moved(L, std::polar(1.0, w.phi[k]), w.configurations[k].R, w.configurations[k].S));
    const auto t = e.transmission();
    EXPECT_EQ(t.min_G, a.transmission.min_G);
    EXPECT_EQ(t.max_G, a.transmission.max_G);
    EXPECT_EQ(t.min_H, a.transmission.min_H);
    EXPECT_EQ(t.max_H, a.transmission.max_H);
    EXPECT_EQ(e.footprint().x_min, a.footprint.x_min);
    EXPECT_EQ(e.footprint().x_max, a.footprint.x_max);
    EXPECT_EQ(e.footprint().y_min, a.footprint.y_min);
    EXPECT_EQ(e.footprint().y_max, a.footprint.y_max);
  }
  EXPECT_GT(with_branch, 10);
}

// The classification of a shared analysis equals the independent one's exactly. Its numbers are maxima
// over the samples of a branch, and each trace places its own samples (the step control also sees the
// member's own coupler angle): where the maximum sits at a kink (a dyad passing its collinear position,
// |arg| through pi) or a turning point's square-root end, it moves with the grid, up to the slope times
// the grid step 2 pi / 720. So most agree to 1e-6 and all to that resolution (where the maximum is, is not
// compared: two near-equal maxima trade places).
struct Agreement {
  int compared = 0, within_1e6 = 0;
  double worst = 0;
  void add(double x, double y, double resolution, const char* what) {
    const double d = std::abs(x - y) / (1 + std::abs(x) + std::abs(y));
    ++compared;
    within_1e6 += d <= 1e-6;
    worst = std::max(worst, d);
    EXPECT_LE(d, resolution) << what << ": " << x << " vs " << y;
  }
};

void expect_same(const std::vector<CandidateMetrics>& shared, const std::vector<CandidateMetrics>& alone,
                 Agreement* agreement) {
  ASSERT_EQ(shared.size(), alone.size());
  for (std::size_t i = 0; i < shared.size(); ++i) {
    SCOPED_TRACE(i);
    const CandidateMetrics &s = shared[i], &a = alone[i];
    EXPECT_EQ(s.analysed, a.analysed);
    EXPECT_EQ(s.problem, a.problem);
    EXPECT_EQ(s.crank_fully_rotates, a.crank_fully_rotates);
    EXPECT_EQ(s.k, a.k);
    EXPECT_EQ(s.k_on_working_branch, a.k_on_working_branch);
    EXPECT_EQ(s.working_branch_tasks, a.working_branch_tasks);
    EXPECT_EQ(s.defects.circuit, a.defects.circuit);
    EXPECT_EQ(s.defects.branch, a.defects.branch);
    EXPECT_EQ(s.defects.order, a.defects.order);
    EXPECT_EQ(s.defects.unreached, a.defects.unreached);
    EXPECT_EQ(s.branches, a.branches);
    EXPECT_EQ(s.circuits, a.circuits);
    EXPECT_EQ(s.turning_points, a.turning_points);
    EXPECT_EQ(s.link_length_ratio, a.link_length_ratio);
    agreement->add(s.structural_error, a.structural_error, 1e-3, "structural error");
    agreement->add(s.structural_error_at_tasks, a.structural_error_at_tasks, 1e-7, "structural error at tasks");
    for (auto [x, y] : {std::pair{s.transmission.min_G, a.transmission.min_G}, {s.transmission.max_G, a.transmission.max_G},
                        {s.transmission.min_H, a.transmission.min_H}, {s.transmission.max_H, a.transmission.max_H}})
      agreement->add(x, y, 5e-2, "transmission angle");
    for (auto [x, y] : {std::pair{s.footprint.x_min, a.footprint.x_min}, {s.footprint.x_max, a.footprint.x_max},
                        {s.footprint.y_min, a.footprint.y_min}, {s.footprint.y_max, a.footprint.y_max}})
      agreement->add(x, y, 1e-3, "footprint");
  }
}

// A second method at the same samples: each member's own configuration at the traced member's (phi, S),
// from its own eq. 38 (configuration_at), gives the same transmission angles and footprint as the map.
void expect_own_motion(const Linkage& base, const Linkage& member, const TaskSpec& spec, const CandidateMetrics& shared) {
  const mechanism::TargetFunction target{[&spec](double phi) { return spec.target.value(phi); }, spec.phi_start};
  const mechanism::FunctionAnalysis a = mechanism::analyze_function_generator(base, &spec.tasks, &target);
  ASSERT_GE(a.working_branch, 0);
  const mechanism::Branch& w = a.turn.branches[static_cast<std::size_t>(a.working_branch)];
  MotionExtent e;
  for (std::size_t k = 0; k < w.phi.size(); ++k) {
    const mechanism::Configuration c = mechanism::configuration_at(member, w.phi[k], w.configurations[k].S);
    e.add(mechanism::moved(member, std::polar(1.0, w.phi[k]), c.R, w.configurations[k].S));
  }
  const auto t = e.transmission();
  EXPECT_NEAR(t.min_G, shared.transmission.min_G, 1e-7);
  EXPECT_NEAR(t.max_G, shared.transmission.max_G, 1e-7);
  EXPECT_NEAR(t.min_H, shared.transmission.min_H, 1e-7);
  EXPECT_NEAR(t.max_H, shared.transmission.max_H, 1e-7);
  EXPECT_NEAR(e.footprint().x_min, shared.footprint.x_min, 1e-9);
  EXPECT_NEAR(e.footprint().x_max, shared.footprint.x_max, 1e-9);
  EXPECT_NEAR(e.footprint().y_min, shared.footprint.y_min, 1e-9);
  EXPECT_NEAR(e.footprint().y_max, shared.footprint.y_max, 1e-9);
}

std::vector<CandidateMetrics> analyse(const CandidateSet& set, const TaskSpec& spec, bool share) {
  BatchOptions o;
  o.threads = 2;
  o.share_cognates = share;
  return analyze_candidates(set, spec, o);
}

TEST(SharedCognateAnalysis, AgreesWithThreeIndependentAnalyses) {
  const auto d = testing::planted_design(2026);
  std::vector<Linkage> physical;
  // Planted linkages (full rotation, 11 points) against the first one's task; random ones with turning
  // points. Some members come in the swapped labelling (orbit elements 3-5).
  for (std::uint64_t seed : {2026u, 7u, 99u}) physical.push_back(testing::planted_design(seed).linkage);
  std::mt19937_64 rng(41);
  for (int i = 0; i < 60; ++i) {
    const Linkage L = mechanism::random_linkage(rng);
    physical.push_back(L);
    if (i % 2 == 0) physical.push_back(swapped(mechanism::cognates(L)[1]));
  }
  physical.push_back(swapped(mechanism::cognates(d.linkage)[2]));
  const CandidateSet set = design_candidates(physical);
  ASSERT_EQ(set.candidates.size(), 3u * 63u);
  const auto shared = analyse(set, d.spec, true);
  Agreement agreement;
  expect_same(shared, analyse(set, d.spec, false), &agreement);
  EXPECT_GE(agreement.within_1e6, 0.9 * agreement.compared);
  std::printf("%d of %d numbers within 1e-6 (relative), the largest difference %.2e\n", agreement.within_1e6,
              agreement.compared, agreement.worst);
  int checked = 0;
  for (std::size_t t = 0; t < set.triples(); ++t) {
    if (!shared[3 * t].analysed || shared[3 * t].transmission.max == 0) continue;  // no working branch
    for (std::size_t m = 1; m < 3; ++m)
      expect_own_motion(set.candidates[3 * t].linkage, set.candidates[3 * t + m].linkage, d.spec, shared[3 * t + m]);
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

// Planted designs against their own task and target: 11-point triples whose crank turns fully.
TEST(SharedCognateAnalysis, AgreesOnPlantedElevenPointTriples) {
  Agreement agreement;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE(seed);
    const auto d = testing::planted_design(seed);
    const CandidateSet set = design_candidates({swapped(mechanism::cognates(d.linkage)[2]), d.linkage});
    ASSERT_EQ(set.candidates.size(), 3u);
    const auto shared = analyse(set, d.spec, true);
    for (const auto& m : shared) EXPECT_EQ(m.k, 11);
    expect_same(shared, analyse(set, d.spec, false), &agreement);
    for (std::size_t m = 1; m < 3; ++m) expect_own_motion(set.candidates[0].linkage, set.candidates[m].linkage, d.spec, shared[m]);
  }
  EXPECT_GE(agreement.within_1e6, 0.9 * agreement.compared);
}

// A member that is no image of the traced one is traced itself; a degenerate first member hands the trace
// to the next.
TEST(SharedCognateAnalysis, TracesMembersThatAreNoImageAndSkipsDegenerateOnes) {
  const auto d = testing::planted_design(99);
  std::mt19937_64 rng(5);
  const auto triple = mechanism::cognates(d.linkage);
  Linkage degenerate = triple[0];
  degenerate.G = degenerate.D;  // link DG of zero length
  CandidateSet set;
  const std::vector<Linkage> members = {degenerate, triple[1], triple[2], d.linkage, mechanism::random_linkage(rng), triple[1]};
  for (std::size_t i = 0; i < members.size(); ++i) {
    Candidate c;
    c.linkage = members[i];
    c.triple = 0;  // unset: runs of one triple index are still cut into units of 3
    c.member = static_cast<int>(i % 3);
    set.candidates.push_back(c);
  }
  const auto shared = analyse(set, d.spec, true);
  EXPECT_FALSE(shared[0].analysed);
  EXPECT_FALSE(shared[0].problem.empty());
  EXPECT_EQ(shared[1].k, 11);
  EXPECT_EQ(shared[2].k, 11);
  Agreement agreement;
  expect_same(shared, analyse(set, d.spec, false), &agreement);
}

// Each triple is one unit of work, whichever thread takes it: the results do not depend on the threads.
TEST(SharedCognateAnalysis, TheSameOnOneThreadAsOnTwo) {
  const auto d = testing::planted_design(7);
  std::vector<Linkage> physical = {d.linkage};
  std::mt19937_64 rng(12);
  for (int i = 0; i < 12; ++i) physical.push_back(mechanism::random_linkage(rng));
  const CandidateSet set = design_candidates(physical);
  BatchOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = analyze_candidates(set, d.spec, one), b = analyze_candidates(set, d.spec, two);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].k, b[i].k);
    EXPECT_EQ(a[i].branches, b[i].branches);
    EXPECT_EQ(a[i].structural_error, b[i].structural_error);
    EXPECT_EQ(a[i].transmission.min, b[i].transmission.min);
    EXPECT_EQ(a[i].transmission.max, b[i].transmission.max);
    EXPECT_EQ(a[i].footprint.width(), b[i].footprint.width());
  }
}

}  // namespace
}  // namespace sixbar::candidates
