// The tracked crank turn (CrankTurnMethod::tracked) against the reference implementation, its parts
// (the Laurent form of the sextic, Aberth's iteration, Newton on the loop equations), and the linkage whose
// reference trace chattered.
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "mechanism/crank_turn.h"
#include "mechanism/function_analysis.h"
#include "support/planting.h"
#include "mechanism/real_configuration.h"
#include "mechanism/sextic_family.h"
#include "mechanism/task_interpolant.h"
#include "test_support.h"

namespace sixbar::mechanism {
namespace {

constexpr double kTwoPi = 6.283185307179586;

double largest_coefficient(const Sextic& s) {
  double m = 0;
  for (const Complex& c : s.c) m = std::max(m, std::abs(c));
  return m;
}

TEST(SexticFamily, EqualsThePerAngleSextic) {
  std::mt19937_64 rng(71);
  for (int trial = 0; trial < 20; ++trial) {
    const Linkage l = random_linkage(rng);
    const SexticFamily family(l);
    for (double phi : {0.0, 0.7, 2.1, 3.3, 5.9}) {
      const Sextic a = family.at(phi), b = position_sextic(l, phi);
      for (int n = 0; n <= 6; ++n) EXPECT_LT(std::abs(a.c[n] - b.c[n]), 1e-12 * largest_coefficient(b));
    }
  }
}

// From roots perturbed by 1e-3, Aberth's iteration returns the companion eigenvalues, in the given order.
TEST(SexticFamily, AberthFindsTheEigenvalueRoots) {
  std::mt19937_64 rng(72);
  for (int trial = 0; trial < 20; ++trial) {
    const Linkage l = random_linkage(rng);
    const Sextic p = position_sextic(l, 1.1);
    std::array<Complex, 6> exact{}, z;
    ASSERT_EQ(sextic_roots(p, exact), 6);
    for (int i = 0; i < 6; ++i) z[i] = exact[i] + testing::random_complex(rng, 1e-3);
    ASSERT_TRUE(aberth_roots(p, z));
    for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(z[i] - exact[i]), 1e-9 * (1 + std::abs(exact[i])));
  }
}

// Newton on the loop equations from a perturbed real configuration returns it, closing eq. 27-28.
TEST(RealConfiguration, NewtonClosesTheLoops) {
  std::mt19937_64 rng(73);
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Linkage l = random_linkage(rng);
    const Positions p = solve_positions(l, 0.4);
    const Complex Q = std::polar(1.0, 0.4);
    for (int k = 0; k < p.count; ++k) {
      const Configuration& c = p.configurations[k];
      if (!c.is_real) continue;
      const auto q = refine_real_configuration(l, Q, c.S * std::polar(1.0, 1e-4), c.R * std::polar(1.0, -1e-4));
      ASSERT_TRUE(q.converged);
      EXPECT_LT(std::abs(q.S - c.S), 1e-9);
      EXPECT_LT(loop_residual(l, 0.4, real_configuration(l, Q, q.S, q.R)), 1e-12);
      // One of the two rotations that close each dyad alone is the configuration's.
      const auto r = dyad_rotations(l, Q, q.S);
      EXPECT_LT(std::min(std::abs(r[0] - q.R), std::abs(r[1] - q.R)), 1e-6);
      EXPECT_LT(std::min(std::abs(r[2] - q.R), std::abs(r[3] - q.R)), 1e-6);
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

// How many times the branches pass crank angle phi (mod 2 pi).
int passes(const CrankTurn& turn, double phi) {
  int n = 0;
  for (const Branch& b : turn.branches) {
    const int laps = b.closed ? b.turns : 2;
    for (int lap = -1; lap <= laps; ++lap) {
      const double t = phi + kTwoPi * lap;
      if (t >= b.phi.front() && t < b.phi.back() && !(b.closed && t >= b.phi.front() + kTwoPi * b.turns)) ++n;
    }
  }
  return n;
}

// The linkage whose reference trace chattered: where two real branches cross in psi with different coupler
// angles, the sextic's double root split off the unit circle by more than real_tolerance and R = N / Delta
// was 0 / 0, so real flags flickered and the step fell to its floor (reference: 4,011 branches, 2,440
// turning points, 871,175 solves; with the cap it is cut). Turning points are common solutions of P = 0 and
// S dP/dS = 0 for P = Q^3 S^3 E, whose Newton polygon is the hexagon with vertices (3,0), (0,3), (-3,3),
// (-3,0), (0,-3), (3,-3) (area 27): by Bernstein's theorem at most 2 * 27 = 54 of them. Open branches
// are as many as turning points (two ends at each), closed ones at most 6.
TEST(TrackedCrankTurn, TheChatteringLinkageIsTracedSanely) {
  Linkage l;
  l.C = {0.030277250039336265, -0.1058601831365739};
  l.D = {2.2103011076901331, 1.3581078066132575};
  l.F = {0.076779003380548438, 0.0001750555083028793};
  l.G = {-0.057602086087980453, 0.23723867889490458};
  l.H = {-0.19538125299336168, 0.0019335965907775893};
  const CrankTurn turn = trace_crank_turn(l);
  EXPECT_EQ(turn.status, TraceStatus::complete);
  EXPECT_LE(turn.turning_points.size(), 54u);
  EXPECT_LE(turn.branches.size(), turn.turning_points.size() + 6);
  EXPECT_LT(turn.samples, CrankTurnOptions{}.max_solves);
  for (int k = 0; k < 200; ++k) {
    const double phi = kTwoPi * (k + 0.123) / 200;
    EXPECT_EQ(passes(turn, phi), solve_positions(l, phi).real_count()) << "phi " << phi;
  }
  std::vector<int> uses(turn.turning_points.size(), 0);
  for (const Branch& b : turn.branches) {
    if (b.start_turning_point >= 0) ++uses[std::size_t(b.start_turning_point)];
    if (b.end_turning_point >= 0) ++uses[std::size_t(b.end_turning_point)];
    for (std::size_t k = 1; k < b.phi.size(); ++k) EXPECT_LT(std::abs(b.psi[k] - b.psi[k - 1]), 0.5);
  }
  for (int u : uses) EXPECT_EQ(u, 2);
  for (const TurningPoint& tp : turn.turning_points) {
    const int before = solve_positions(l, tp.phi - 1e-6).real_count();
    const int after = solve_positions(l, tp.phi + 1e-6).real_count();
    EXPECT_EQ(std::abs(before - after), 2) << "turning point at " << tp.phi;
  }
}

// The cap on solves ends the trace with a typed status instead of running on.
TEST(TrackedCrankTurn, TheCapOnSolvesCutsTheTrace) {
  std::mt19937_64 rng(74);
  CrankTurnOptions options;
  options.max_solves = 300;
  const CrankTurn turn = trace_crank_turn(random_linkage(rng), options);
  EXPECT_EQ(turn.status, TraceStatus::cut_at_max_solves);
  EXPECT_LT(turn.traced_to, kTwoPi);
  // The sampling stops at the cap; each turning point found before it costs one solve more.
  EXPECT_LE(turn.samples, options.max_solves + int(turn.turning_points.size()) + 1);
  for (const Branch& b : turn.branches) EXPECT_FALSE(b.closed);
}

void expect_same_analysis(const FunctionAnalysis& ref, const FunctionAnalysis& fast, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(ref.turn.branches.size(), fast.turn.branches.size());
  ASSERT_EQ(ref.turn.turning_points.size(), fast.turn.turning_points.size());
  EXPECT_EQ(ref.turn.num_circuits, fast.turn.num_circuits);
  for (std::size_t k = 0; k < ref.turn.turning_points.size(); ++k)
    EXPECT_NEAR(ref.turn.turning_points[k].phi, fast.turn.turning_points[k].phi, 1e-8);
  for (std::size_t b = 0; b < ref.turn.branches.size(); ++b) {
    EXPECT_EQ(ref.turn.branches[b].closed, fast.turn.branches[b].closed);
    EXPECT_EQ(ref.turn.branches[b].circuit, fast.turn.branches[b].circuit);
  }
  EXPECT_EQ(ref.working_branch, fast.working_branch);
  EXPECT_EQ(ref.crank_fully_rotates, fast.crank_fully_rotates);
  EXPECT_EQ(ref.task_points_reached, fast.task_points_reached);
  EXPECT_EQ(ref.task_points_branch, fast.task_points_branch);
  EXPECT_EQ(ref.defects.circuit, fast.defects.circuit);
  EXPECT_EQ(ref.defects.branch, fast.defects.branch);
  EXPECT_EQ(ref.defects.order, fast.defects.order);
  EXPECT_EQ(ref.defects.unreached, fast.defects.unreached);
  for (std::size_t j = 0; j < ref.tasks.size(); ++j) {
    EXPECT_EQ(ref.tasks[j].reached, fast.tasks[j].reached);
    EXPECT_EQ(ref.tasks[j].branch, fast.tasks[j].branch);
    EXPECT_NEAR(ref.tasks[j].psi_error, fast.tasks[j].psi_error, 1e-9);
  }
  EXPECT_NEAR(ref.structural_error_at_tasks, fast.structural_error_at_tasks, 1e-9);
  ASSERT_EQ(ref.structural_error.has_value(), fast.structural_error.has_value());
  if (ref.structural_error) {
    EXPECT_NEAR(*ref.structural_error, *fast.structural_error, 1e-9);
  }
  // On an open working branch the extremes of the transmission angles and of the footprint sit at its
  // turning points, where a dyad is at a dead point and the angle goes as the square root of psi's error
  // there (itself the square root of the turning point's 1e-12 rad bisection width).
  const double tolerance = ref.crank_fully_rotates ? 1e-9 : 1e-2;
  EXPECT_NEAR(ref.transmission.min, fast.transmission.min, tolerance);
  EXPECT_NEAR(ref.transmission.max, fast.transmission.max, tolerance);
  EXPECT_NEAR(ref.footprint.width(), fast.footprint.width(), tolerance);
  EXPECT_NEAR(ref.footprint.height(), fast.footprint.height(), tolerance);
}

// Over 100 random linkages and 100 planted tasks (with their trigonometric target): the same branches,
// circuits, turning points, k, defects, structural errors and transmission angles as the reference.
TEST(TrackedCrankTurn, AgreesWithTheReference) {
  AnalysisOptions reference;
  reference.crank_turn.method = CrankTurnMethod::reference;
  std::mt19937_64 rng(75);
  int compared = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Linkage l = random_linkage(rng);
    const FunctionAnalysis ref = analyze_function_generator(l, nullptr, nullptr, reference);
    // Where the reference chatters (crossing branches, see above) it is no reference.
    if (ref.turn.samples > 4000) continue;
    expect_same_analysis(ref, analyze_function_generator(l), "random linkage " + std::to_string(trial));
    ++compared;
  }
  EXPECT_GE(compared, 95);
  std::mt19937_64 planting(76);
  for (int trial = 0; trial < 100; ++trial) {
    const auto planted = plant_task(planting);
    ASSERT_TRUE(planted.has_value());
    const TargetFunction target = trigonometric_target(planted->tasks);
    const FunctionAnalysis ref = analyze_function_generator(planted->linkage, &planted->tasks, &target, reference);
    const FunctionAnalysis fast = analyze_function_generator(planted->linkage, &planted->tasks, &target);
    EXPECT_EQ(fast.task_points_reached, 11);
    expect_same_analysis(ref, fast, "planted task " + std::to_string(trial));
    // branch_psi (Newton on the loops from the branch) is the sextic's real root nearest to the branch,
    // as the first implementation found it. Both close the loops to round-off; where a dyad is near a dead
    // point psi is that round-off times a condition number of up to ~1e4.
    for (int j = 0; j < 2 * kTaskPositions; ++j) {
      const double phi = kTwoPi * (j + 0.37) / (2 * kTaskPositions);
      const double psi = branch_psi(fast.turn, fast.working_branch, planted->linkage, phi);
      const Positions at = solve_positions(planted->linkage, phi);
      double nearest = 1e300;
      for (int r = 0; r < at.count; ++r)
        if (at.configurations[r].is_real)
          nearest = std::min(nearest, std::abs(wrap_angle(at.configurations[r].psi() - psi)));
      EXPECT_LT(nearest, 1e-10) << "planted task " << trial << " phi " << phi;
    }
  }
}

// analyze_function_generator is called from several threads at once by the candidates stage: two threads
// analysing the same linkages give bit-identical results to one.
TEST(TrackedCrankTurn, ConcurrentAnalysesAgreeWithSerialOnes) {
  std::mt19937_64 rng(77);
  std::vector<Linkage> linkages;
  for (int i = 0; i < 16; ++i) linkages.push_back(random_linkage(rng));
  std::vector<FunctionAnalysis> serial, a(linkages.size()), b(linkages.size());
  for (const Linkage& l : linkages) serial.push_back(analyze_function_generator(l));
  auto run = [&](std::vector<FunctionAnalysis>* out) {
    for (std::size_t i = 0; i < linkages.size(); ++i) (*out)[i] = analyze_function_generator(linkages[i]);
  };
  std::thread first(run, &a), second(run, &b);
  first.join();
  second.join();
  for (std::size_t i = 0; i < linkages.size(); ++i)
    for (const auto* other : {&a[i], &b[i]}) {
      ASSERT_EQ(other->turn.branches.size(), serial[i].turn.branches.size());
      for (std::size_t k = 0; k < serial[i].turn.branches.size(); ++k)
        EXPECT_EQ(other->turn.branches[k].psi, serial[i].turn.branches[k].psi);
      EXPECT_EQ(other->transmission.min, serial[i].transmission.min);
    }
}

}  // namespace
}  // namespace sixbar::mechanism
