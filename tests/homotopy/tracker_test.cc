#include "homotopy/tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "homotopy/linear_solver.h"
#include "homotopy/parameter_homotopy.h"
#include "homotopy/solve.h"
#include "homotopy/total_degree.h"
#include "test_systems.h"

namespace sixbar::homotopy {
namespace {

using testing::CircleHyperbola;
using testing::Cyclic;
using testing::Katsura;
using testing::NoisyQuadratic;
using testing::OneFiniteThreeAtInfinity;
using testing::Univariate;

std::vector<Complex> random_vector(std::mt19937_64& rng, int n) {
  std::normal_distribution<double> g;
  std::vector<Complex> v(n);
  for (auto& z : v) z = Complex(g(rng), g(rng));
  return v;
}

double max_residual(const System& f, const std::vector<Complex>& p, const std::vector<Complex>& x) {
  std::vector<Complex> r(f.num_variables());
  f.evaluate(x.data(), p.data(), r.data(), nullptr, nullptr);
  double m = 0;
  for (const Complex& v : r) m = std::max(m, std::abs(v));
  return m;
}

double distance(const std::vector<Complex>& a, const std::vector<Complex>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

double max_abs(const std::vector<Complex>& x) {
  double m = 0;
  for (const Complex& v : x) m = std::max(m, std::abs(v));
  return m;
}

// The finite nonsingular endpoints of a total-degree solve, each checked by its residual in F.
struct Collected {
  SolveSummary summary;
  std::vector<Endpoint> endpoints;
  std::vector<std::vector<Complex>> distinct;  // successes, de-duplicated here independently of the solver
};

Collected solve_all(const System& f, const std::vector<Complex>& p, SolveOptions options = {}) {
  Collected c;
  c.summary = solve_total_degree(f, p, options, [&](const Endpoint& e) { c.endpoints.push_back(e); });
  for (const Endpoint& e : c.endpoints) {
    if (!is_success(e.result.code)) continue;
    bool seen = false;
    for (const auto& y : c.distinct) seen = seen || distance(y, e.result.x) < 1e-6;
    if (!seen) c.distinct.push_back(e.result.x);
  }
  return c;
}

// Steps (accepted and rejected) of the paths that ended at infinity.
int infinite_steps(const Collected& c) {
  int steps = 0;
  for (const Endpoint& e : c.endpoints)
    if (e.result.code == PathCode::at_infinity) steps += e.result.steps + e.result.rejected_steps;
  return steps;
}

// Options for OneFiniteThreeAtInfinity with a late endgame, no double-double pass, and a step budget of
// `budget` beyond |x| = 10 (large_norm).
SolveOptions late_with_large_norm(int budget) {
  SolveOptions o;
  o.projective = false;  // the tests for divergence while tracking judge affine coordinates
  o.tracker.endgame.start = 1e-8;
  o.tracker.precision.double_double_pass = false;
  o.tracker.divergence.large_norm = 10;
  o.tracker.divergence.large_norm_steps = budget;
  return o;
}

// The distinct nonsingular solutions of f at p, from the total-degree start system.
std::vector<std::vector<Complex>> distinct_solutions(const System& f, const std::vector<Complex>& p) {
  std::vector<std::vector<Complex>> out;
  solve_total_degree(f, p, {}, [&](const Endpoint& e) {
    if (is_success(e.result.code) && !e.duplicate) out.push_back(e.result.x);
  });
  return out;
}

TEST(DenseLU, SolvesRandomSystemsInDoubleAndDoubleDouble) {
  std::mt19937_64 rng(3);
  for (int n : {1, 2, 5, 11}) {
    const auto a = random_vector(rng, n * n);
    const auto x = random_vector(rng, n);
    std::vector<Complex> b(n, 0.0);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k) b[i] += a[i + n * k] * x[k];
    DenseLU<Complex> lu(n);
    ASSERT_TRUE(lu.factor(a.data()));
    lu.solve(b.data());
    EXPECT_LT(distance(b, x), 1e-10);
    std::vector<ComplexDD> add(a.begin(), a.end()), bdd(n, ComplexDD(0.0));
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k) bdd[i] += add[i + n * k] * ComplexDD(x[k]);
    DenseLU<ComplexDD> ludd(n);
    ASSERT_TRUE(ludd.factor(add.data()));
    ludd.solve(bdd.data());
    for (int i = 0; i < n; ++i) EXPECT_LT(std::abs(to_double(bdd[i] - ComplexDD(x[i]))), 1e-25);
  }
  DenseLU<Complex> singular(2);
  const std::vector<Complex> zero(4, 0.0);
  EXPECT_FALSE(singular.factor(zero.data()));
}

// dH/dx and dH/dt against central differences at random points, for both homotopies.
void expect_derivatives_match_differences(const Homotopy& h, std::mt19937_64& rng) {
  const int n = h.num_variables();
  for (int trial = 0; trial < 5; ++trial) {
    auto x = random_vector(rng, n);
    const Complex t = random_vector(rng, 1)[0];
    std::vector<Complex> f(n), hx(n * n), ht(n), fp(n), fm(n);
    h.evaluate(x.data(), t, f.data(), hx.data(), ht.data());
    const double e = 1e-6;
    h.evaluate(x.data(), t + e, fp.data(), nullptr, nullptr);
    h.evaluate(x.data(), t - e, fm.data(), nullptr, nullptr);
    for (int i = 0; i < n; ++i) EXPECT_LT(std::abs((fp[i] - fm[i]) / (2 * e) - ht[i]), 1e-6 * (1 + std::abs(ht[i])));
    for (int k = 0; k < n; ++k) {
      auto xp = x, xm = x;
      xp[k] += e, xm[k] -= e;
      h.evaluate(xp.data(), t, fp.data(), nullptr, nullptr);
      h.evaluate(xm.data(), t, fm.data(), nullptr, nullptr);
      for (int i = 0; i < n; ++i) {
        const Complex d = hx[i + n * k];
        EXPECT_LT(std::abs((fp[i] - fm[i]) / (2 * e) - d), 1e-6 * (1 + std::abs(d)));
      }
    }
    // The double-double evaluation agrees with the double one.
    std::vector<ComplexDD> xdd(x.begin(), x.end()), fdd(n), hxdd(n * n), htdd(n);
    h.evaluate(xdd.data(), ComplexDD(t), fdd.data(), hxdd.data(), htdd.data());
    for (int i = 0; i < n; ++i) EXPECT_LT(std::abs(to_double(fdd[i]) - f[i]), 1e-12 * (1 + std::abs(f[i])));
  }
}

TEST(TotalDegreeHomotopy, DerivativesMatchDifferencesAndStartSolutionsSolveTheStartSystem) {
  std::mt19937_64 rng(5);
  const Cyclic f(4);
  const TotalDegreeHomotopy h(f, {}, Complex(0.6, 0.8));
  EXPECT_EQ(h.num_paths(), 24u);
  expect_derivatives_match_differences(h, rng);
  std::vector<Complex> x(4), r(4);
  std::vector<std::vector<Complex>> starts;
  for (std::size_t k = 0; k < h.num_paths(); ++k) {
    h.start_solution(k, x.data());
    h.evaluate(x.data(), 1.0, r.data(), nullptr, nullptr);
    for (const Complex& v : r) EXPECT_LT(std::abs(v), 1e-14);
    for (const auto& y : starts) EXPECT_GT(distance(x, y), 0.1);  // all distinct
    starts.push_back(x);
  }
}

TEST(ParameterHomotopy, DerivativesMatchDifferencesAndEndsAreTheTwoSystems) {
  std::mt19937_64 rng(6);
  const Katsura f(3, true);
  const auto p0 = random_vector(rng, 4), p1 = random_vector(rng, 4);
  ParameterHomotopy h(f, p0, p1, Complex(0.28, 0.96));
  expect_derivatives_match_differences(h, rng);
  const auto x = random_vector(rng, 4);
  std::vector<Complex> a(4), b(4);
  h.evaluate(x.data(), 1.0, a.data(), nullptr, nullptr);
  f.evaluate(x.data(), p0.data(), b.data(), nullptr, nullptr);
  EXPECT_LT(distance(a, b), 1e-14);
  h.evaluate(x.data(), 0.0, a.data(), nullptr, nullptr);
  f.evaluate(x.data(), p1.data(), b.data(), nullptr, nullptr);
  EXPECT_LT(distance(a, b), 1e-14);
  EXPECT_THROW(ParameterHomotopy(f, p0, std::vector<Complex>(3), 1.0), std::invalid_argument);
  auto bad = p1;
  bad[2] = Complex(std::nan(""), 0);
  EXPECT_THROW(ParameterHomotopy(f, p0, bad, 1.0), std::invalid_argument);
  EXPECT_THROW(TotalDegreeHomotopy(f, bad, 1.0), std::invalid_argument);
}

TEST(Tracker, CircleAndHyperbolaGiveTheirFourKnownSolutions) {
  const CircleHyperbola f;
  const Collected c = solve_all(f, {});
  EXPECT_EQ(c.summary.nonsingular_finite, 4u);
  EXPECT_EQ(c.summary.real, 4u);
  const std::vector<std::vector<Complex>> known = {{1, 2}, {2, 1}, {-1, -2}, {-2, -1}};
  for (const auto& k : known) {
    bool found = false;
    for (const auto& y : c.distinct) found = found || distance(k, y) < 1e-12;
    EXPECT_TRUE(found) << k[0] << ", " << k[1];
  }
}

TEST(Tracker, DoubleRootIsSingularWithCycleNumberTwoAndSimpleRootIsFound) {
  const Univariate f({-4.0, 8.0, -5.0, 1.0});  // (x - 1)(x - 2)^2
  const Collected c = solve_all(f, {});
  ASSERT_EQ(c.endpoints.size(), 3u);
  EXPECT_EQ(c.summary.nonsingular_finite, 1u);
  EXPECT_EQ(c.summary.singular, 2u);
  for (const Endpoint& e : c.endpoints) {
    if (is_success(e.result.code)) {
      EXPECT_LT(std::abs(e.result.x[0] - 1.0), 1e-13);
      EXPECT_LT(e.result.condition, 100);
    } else {
      EXPECT_EQ(e.result.code, PathCode::singular);
      EXPECT_EQ(e.result.cycle_number, 2);
      EXPECT_LT(std::abs(e.result.x[0] - 2.0), 1e-6);
    }
  }
}

// Two simple roots 1e-7 apart: condition numbers near 1e7, above the double-double verification
// threshold; both must come out as distinct nonsingular solutions.
TEST(Tracker, CloseSimpleRootsAreBothNonsingular) {
  const double delta = 1e-7;
  const Univariate f({1.0 + delta, -(2.0 + delta), 1.0});  // (x - 1)(x - 1 - delta)
  const Collected c = solve_all(f, {});
  EXPECT_EQ(c.summary.nonsingular_finite, 2u);
  ASSERT_EQ(c.endpoints.size(), 2u);
  for (const Endpoint& e : c.endpoints) {
    EXPECT_TRUE(is_success(e.result.code));
    EXPECT_GT(e.result.condition, 1e6);
    EXPECT_LT(e.result.residual, 1e-15);
  }
  // The roots of the polynomial with double-rounded coefficients: each moves by up to eps / delta.
  const double gap = std::abs(c.endpoints[0].result.x[0] - c.endpoints[1].result.x[0]);
  EXPECT_NEAR(gap, delta, 1e-8);
}

TEST(Tracker, PathsToInfinityAreClassifiedAndTheFiniteSolutionKept) {
  const OneFiniteThreeAtInfinity f;
  const Collected c = solve_all(f, {});
  EXPECT_EQ(c.summary.nonsingular_finite, 1u);
  EXPECT_EQ(c.summary.at_infinity, 3u);
  ASSERT_EQ(c.distinct.size(), 1u);
  EXPECT_LT(distance(c.distinct[0], {1.0, 1.0}), 1e-12);
}

TEST(Tracker, KatsuraHasAllTwoToTheNSolutions) {
  for (int n = 2; n <= 8; ++n) {
    const Katsura f(n);
    const Collected c = solve_all(f, {});
    const std::size_t expected = std::size_t{1} << n;
    EXPECT_EQ(c.summary.nonsingular_finite, expected) << "katsura-" << n;
    EXPECT_EQ(c.distinct.size(), expected) << "katsura-" << n;
    EXPECT_EQ(c.summary.failed, 0u) << "katsura-" << n;
    for (const auto& x : c.distinct) EXPECT_LT(max_residual(f, {}, x), 1e-11) << "katsura-" << n;
  }
}

TEST(Tracker, CyclicFiveAndSixHave70And156Solutions) {
  for (auto [n, expected] : {std::pair{5, std::size_t{70}}, std::pair{6, std::size_t{156}}}) {
    const Cyclic f(n);
    const Collected c = solve_all(f, {});
    EXPECT_EQ(c.summary.nonsingular_finite, expected) << "cyclic-" << n;
    EXPECT_EQ(c.distinct.size(), expected) << "cyclic-" << n;
    for (const auto& x : c.distinct) EXPECT_LT(max_residual(f, {}, x), 1e-11) << "cyclic-" << n;
  }
}

// 4116 of the 5040 paths diverge, and some finite ones look divergent down to |t| ~ 1e-5: the endgame
// must classify the former without losing any of the 924 solutions.
TEST(Tracker, CyclicSevenHasAll924SolutionsFromItsTotalDegreeStart) {
  const Cyclic f(7);
  const Collected c = solve_all(f, {});
  EXPECT_EQ(c.summary.nonsingular_finite, 924u);
  EXPECT_EQ(c.distinct.size(), 924u);
  EXPECT_EQ(c.summary.at_infinity + c.summary.singular, 5040u - 924u);
  for (const auto& x : c.distinct) EXPECT_LT(max_residual(f, {}, x), 1e-10);
}

TEST(Solve, ResultsDoNotDependOnTheThreadCountAndArriveInPathOrder) {
  const Cyclic f(5);
  SolveOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const Collected a = solve_all(f, {}, one), b = solve_all(f, {}, two);
  ASSERT_EQ(a.endpoints.size(), 120u);
  ASSERT_EQ(b.endpoints.size(), 120u);
  for (std::size_t k = 0; k < a.endpoints.size(); ++k) {
    EXPECT_EQ(a.endpoints[k].path, k);
    EXPECT_EQ(b.endpoints[k].path, k);
    EXPECT_EQ(a.endpoints[k].result.code, b.endpoints[k].result.code);
    EXPECT_EQ(a.endpoints[k].result.x, b.endpoints[k].result.x);  // bitwise
    EXPECT_EQ(a.endpoints[k].result.steps, b.endpoints[k].result.steps);
  }
}

// Four paths side by side on each thread (SolveOptions::lanes, homotopy/lane_group.h) end bit for bit
// where one path at a time ends, on one thread and two, and with a reorder window of one path a thread,
// where lanes wait idle for the slowest path again and again (a lane that blocked its thread there
// would deadlock: the path holding the window back may be in one of that thread's other lanes).
TEST(Solve, PathsSideBySideEndWhereOnePathAtATimeEnds) {
  const Cyclic f(6);
  SolveOptions alone;
  alone.threads = 1;
  alone.lanes = 1;
  const Collected reference = solve_all(f, {}, alone);
  ASSERT_EQ(reference.endpoints.size(), 720u);
  EXPECT_EQ(reference.summary.nonsingular_finite, 156u);
  for (int threads : {1, 2})
    for (std::size_t window : {std::size_t{256}, std::size_t{1}}) {
      SolveOptions lanes;
      lanes.threads = threads;
      lanes.lanes = 4;
      lanes.reorder_window = window;
      const Collected c = solve_all(f, {}, lanes);
      ASSERT_EQ(c.endpoints.size(), 720u);
      for (std::size_t k = 0; k < c.endpoints.size(); ++k) {
        const PathResult &a = reference.endpoints[k].result, &b = c.endpoints[k].result;
        ASSERT_EQ(c.endpoints[k].path, k);
        EXPECT_EQ(a.code, b.code) << "path " << k << ", " << threads << " threads, window " << window;
        EXPECT_EQ(a.x, b.x) << "path " << k;  // bitwise
        EXPECT_EQ(a.steps, b.steps) << "path " << k;
        EXPECT_EQ(a.rejected_steps, b.rejected_steps) << "path " << k;
      }
    }
}

TEST(ParameterHomotopy, FindsAPlantedSolutionAndTracksItBack) {
  std::mt19937_64 rng(9);
  const Katsura f(3, true);
  const auto p_start = random_vector(rng, 4);
  // The generic start set: all 8 solutions at p_start.
  const std::vector<std::vector<Complex>> start = distinct_solutions(f, p_start);
  ASSERT_EQ(start.size(), 8u);
  // Plant x*: p_target makes it a solution, F(x*; p) = katsura(x*) + p = 0.
  const auto x_star = random_vector(rng, 4);
  std::vector<Complex> zero(4, 0.0), p_target(4);
  const Katsura k(3, true);
  k.evaluate(x_star.data(), zero.data(), p_target.data(), nullptr, nullptr);
  for (auto& v : p_target) v = -v;
  std::vector<std::vector<Complex>> ends;
  const SolveSummary s = solve_parameter_homotopy(f, p_start, p_target, start, {}, [&](const Endpoint& e) {
    if (is_success(e.result.code)) ends.push_back(e.result.x);
  });
  EXPECT_EQ(s.nonsingular_finite, 8u);
  const auto hit = std::count_if(ends.begin(), ends.end(), [&](const auto& y) { return distance(y, x_star) < 1e-10; });
  EXPECT_EQ(hit, 1);
  // And back: x* at p_target goes to one of the start solutions.
  std::vector<Complex> back;
  solve_parameter_homotopy(f, p_target, p_start, {x_star}, {}, [&](const Endpoint& e) {
    EXPECT_TRUE(is_success(e.result.code));
    back = e.result.x;
  });
  const auto found =
      std::count_if(start.begin(), start.end(), [&](const auto& y) { return distance(y, back) < 1e-10; });
  EXPECT_EQ(found, 1);
}

// SolveOptions::start_time: paths resumed where a first pass stopped them (at t = 0.3, the points that
// pass reached) end where the uninterrupted paths do.
TEST(Solve, PathsStartAtTheirOwnStartTime) {
  std::mt19937_64 rng(21);
  const Katsura f(3, true);
  const auto p_start = random_vector(rng, 4), p_target = random_vector(rng, 4);
  const std::vector<std::vector<Complex>> start = distinct_solutions(f, p_start);
  ASSERT_EQ(start.size(), 8u);
  const ParameterHomotopy h(f, p_start, p_target, Complex(0.6, 0.8));
  Tracker tracker(h);
  std::vector<std::vector<Complex>> halfway, full;
  for (const auto& x : start) {
    halfway.push_back(tracker.track(x.data(), 1.0, 0.3).x);
    full.push_back(tracker.track(x.data()).x);
  }
  SolveOptions options;
  options.threads = 2;
  options.start_time = [](std::size_t) { return Complex(0.3); };
  auto from_halfway = [&](std::size_t path, Complex* x) { std::copy(halfway[path].begin(), halfway[path].end(), x); };
  std::size_t count = 0;
  track_paths(h, start.size(), from_halfway, options, [&](const Endpoint& e) {
    ASSERT_TRUE(is_success(e.result.code));
    EXPECT_LT(distance(e.result.x, full[e.path]), 1e-10);
    ++count;
  });
  EXPECT_EQ(count, 8u);
  // Started at t = 1 from the points at t = 0.3, the paths do not end there.
  options.start_time = nullptr;
  std::size_t elsewhere = 0;
  track_paths(h, start.size(), from_halfway, options, [&](const Endpoint& e) {
    elsewhere += !is_success(e.result.code) || distance(e.result.x, full[e.path]) > 1e-6;
  });
  EXPECT_GT(elsewhere, 0u);
}

// A solver that counts its factorizations and delegates to dense LU: the stand-in for a structured one.
template <class S>
class CountingSolver final : public LinearSolverT<S> {
 public:
  CountingSolver(int n, int* count) : lu_(n), count_(count) {}
  bool factor(const S* a) override {
    ++*count_;
    return lu_.factor(a);
  }
  void solve(S* b) const override { lu_.solve(b); }

 private:
  DenseLU<S> lu_;
  int* count_;
};

TEST(ParameterHomotopy, StructuredSolverHookIsUsedAndGivesTheSameEndpoints) {
  std::mt19937_64 rng(12);
  const Katsura f(3, true);
  const auto p_start = random_vector(rng, 4), p_target = random_vector(rng, 4);
  const std::vector<std::vector<Complex>> start = distinct_solutions(f, p_start);
  ASSERT_EQ(start.size(), 8u);
  ParameterHomotopy plain(f, p_start, p_target, Complex(0.6, 0.8));
  ParameterHomotopy hooked(f, p_start, p_target, Complex(0.6, 0.8));
  int count = 0, count_dd = 0;
  hooked.set_linear_solver_factory(
      [&](int n) { return std::make_unique<CountingSolver<Complex>>(n, &count); },
      [&](int n) { return std::make_unique<CountingSolver<ComplexDD>>(n, &count_dd); });
  Tracker a(plain), b(hooked);
  for (const auto& x : start) {
    const PathResult ra = a.track(x.data()), rb = b.track(x.data());
    EXPECT_EQ(ra.code, rb.code);
    EXPECT_EQ(ra.x, rb.x);  // the same arithmetic, so bitwise equal
  }
  EXPECT_GT(count, 8 * 10);  // every step factors through the hook
}

TEST(Tracker, DoubleDoublePassRescuesPathsThatFailInDouble) {
  const NoisyQuadratic f(1e13);
  SolveOptions no_dd;
  no_dd.tracker.precision.double_double_pass = false;
  const Collected without = solve_all(f, {}, no_dd);
  EXPECT_EQ(without.summary.nonsingular_finite, 0u);
  EXPECT_EQ(without.summary.failed, 2u);
  const Collected with = solve_all(f, {});
  EXPECT_EQ(with.summary.nonsingular_finite, 2u);
  EXPECT_EQ(with.summary.double_double, 2u);
  for (const Endpoint& e : with.endpoints) {
    EXPECT_TRUE(e.result.used_double_double);
    const double root = std::abs(e.result.x[0] - 1.1) < 0.5 ? 1.1 : 2.3;
    EXPECT_LT(std::abs(e.result.x[0] - root), 1e-12);
  }
}

// Round-off of 5e16 unit roundoffs: in double the paths fail, the double-double pass tracks them, and at
// the roots Newton in double-double stalls at updates of 1e-16..5e-15, mostly above its tolerance (1e-16):
// without the refinement's noise floor nonsingular roots read as singular, with it every one is kept.
// Ten gammas, so that an update falling below 1e-16 by chance does not decide the test.
TEST(Tracker, RefinementAcceptsNonsingularRootsAtItsNoiseFloor) {
  const NoisyQuadratic f(5e16);
  std::size_t kept = 0, kept_without = 0, singular_without = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SolveOptions floor, no_floor;
    floor.seed = no_floor.seed = seed;
    floor.projective = no_floor.projective = false;  // the noise is injected into the affine residual
    no_floor.tracker.precision.refine_noise_below = 0;
    const Collected with = solve_all(f, {}, floor), without = solve_all(f, {}, no_floor);
    kept += with.summary.nonsingular_finite;
    kept_without += without.summary.nonsingular_finite;
    singular_without += without.summary.singular;
    for (const Endpoint& e : with.endpoints) {
      EXPECT_TRUE(e.result.used_double_double);
      const double root = std::abs(e.result.x[0] - 1.1) < 0.5 ? 1.1 : 2.3;
      EXPECT_LT(std::abs(e.result.x[0] - root), 1e-12);
    }
  }
  EXPECT_EQ(kept, 20u);
  EXPECT_LT(kept_without, 15u);
  EXPECT_EQ(kept_without + singular_without, 20u);
}

// Round-off of 1e9 * eps in every residual: in double the corrector cannot reach its tolerance and, without
// the double-double pass, both paths fail; with residuals refined in double-double (the Jacobian stays in
// double) both roots are found in double tracking, none retracked.
TEST(Tracker, ResidualRefinementTracksThroughRoundOffInDouble) {
  const NoisyQuadratic f(1e9);
  SolveOptions plain;
  plain.tracker.precision.double_double_pass = false;
  const Collected without = solve_all(f, {}, plain);
  EXPECT_EQ(without.summary.nonsingular_finite, 0u);
  SolveOptions refined = plain;
  refined.tracker.corrector.residual_refinement_below = 1e-4;
  const Collected with = solve_all(f, {}, refined);
  EXPECT_EQ(with.summary.nonsingular_finite, 2u);
  EXPECT_EQ(with.summary.double_double, 0u);
  for (const Endpoint& e : with.endpoints) {
    const double root = std::abs(e.result.x[0] - 1.1) < 0.5 ? 1.1 : 2.3;
    EXPECT_LT(std::abs(e.result.x[0] - root), 1e-12);
  }
}

// The same round-off with the corrector accepting updates that stop contracting below 1e-5: both roots
// are found by tracking in double alone, and the final refinement (double-double where Newton in double
// stalls) puts them within 1e-12. A floor below the round-off accepts nothing and both paths fail again.
TEST(Tracker, CorrectorAcceptsPointsAtTheNoiseFloor) {
  const NoisyQuadratic f(1e9);
  SolveOptions accepting;
  accepting.tracker.precision.double_double_pass = false;
  accepting.tracker.corrector.accept_noise_below = 1e-5;
  const Collected with = solve_all(f, {}, accepting);
  EXPECT_EQ(with.summary.nonsingular_finite, 2u);
  EXPECT_EQ(with.summary.double_double, 0u);
  for (const Endpoint& e : with.endpoints) {
    const double root = std::abs(e.result.x[0] - 1.1) < 0.5 ? 1.1 : 2.3;
    EXPECT_LT(std::abs(e.result.x[0] - root), 1e-12);
  }
  SolveOptions too_low = accepting;
  too_low.tracker.corrector.accept_noise_below = 1e-12;
  EXPECT_EQ(solve_all(f, {}, too_low).summary.nonsingular_finite, 0u);
}

// A Jacobian too noisy for the chord iteration in double, with residuals refined in double-double: the
// corrector fails again and again at ever smaller steps. Stopped after 5 such rejections, each path goes
// on in double-double from where it stopped and ends at its root, in fewer steps than without the limit
// (about 120 against 22,000, nearly all rejected).
TEST(Tracker, NoisyRejectionLimitHandsAPathToDoubleDouble) {
  const NoisyQuadratic f(1e9, 1e6);
  SolveOptions crawl;
  crawl.tracker.corrector.residual_refinement_below = 1e-4;
  crawl.tracker.precision.double_double_resume = true;
  SolveOptions limited = crawl;
  limited.tracker.corrector.max_noisy_rejections = 5;
  const Collected without = solve_all(f, {}, crawl), with = solve_all(f, {}, limited);
  ASSERT_EQ(with.summary.nonsingular_finite, 2u);
  int steps_without = 0, steps_with = 0;
  for (const Endpoint& e : without.endpoints) steps_without += e.result.steps + e.result.rejected_steps;
  for (const Endpoint& e : with.endpoints) {
    EXPECT_TRUE(e.result.used_double_double);
    const double root = std::abs(e.result.x[0] - 1.1) < 0.5 ? 1.1 : 2.3;
    EXPECT_LT(std::abs(e.result.x[0] - root), 1e-12);
    steps_with += e.result.steps + e.result.rejected_steps;
  }
  EXPECT_LT(steps_with, steps_without);
}

// The valuation test while tracking and the stop norm classify the three diverging paths before the
// endgame, in fewer steps, and keep the finite solution.
TEST(Tracker, DivergenceTestWhileTrackingStopsDivergingPathsAndKeepsTheFiniteOne) {
  const OneFiniteThreeAtInfinity f;
  SolveOptions late;
  late.projective = false;  // the tests for divergence while tracking judge affine coordinates
  late.tracker.endgame.start = 1e-8;  // the endgame's own valuation test comes late
  const Collected reference = solve_all(f, {}, late);
  SolveOptions early = late;
  early.tracker.divergence.test_norm = 10;
  early.tracker.divergence.test_samples = 2;
  const Collected tested = solve_all(f, {}, early);
  SolveOptions capped = late;
  capped.tracker.divergence.stop_norm = 1e3;
  const Collected stopped = solve_all(f, {}, capped);
  for (const Collected* c : {&reference, &tested, &stopped}) {
    EXPECT_EQ(c->summary.at_infinity, 3u);
    ASSERT_EQ(c->distinct.size(), 1u);
    EXPECT_LT(distance(c->distinct[0], {1.0, 1.0}), 1e-12);
  }
  EXPECT_LT(infinite_steps(tested), infinite_steps(reference));
  EXPECT_LT(infinite_steps(stopped), infinite_steps(reference));
  for (const Endpoint& e : stopped.endpoints) {
    if (e.result.code != PathCode::at_infinity) continue;
    EXPECT_GT(std::abs(e.result.t), 0.0);  // stopped before t = 0
  }
}

// The step budget beyond large_norm: a diverging path stops as too_many_steps within large_norm_steps
// steps of passing it, above it, short of t = 0; the finite solution (|x| = 1.4 < large_norm) is kept.
TEST(Tracker, LargeNormBudgetStopsDivergingPathsAndKeepsTheFiniteOne) {
  const OneFiniteThreeAtInfinity f;
  const SolveOptions late = late_with_large_norm(3);
  const Collected c = solve_all(f, {}, late);
  ASSERT_EQ(c.distinct.size(), 1u);
  EXPECT_LT(distance(c.distinct[0], {1.0, 1.0}), 1e-12);
  int budgeted = 0;
  for (const Endpoint& e : c.endpoints) {
    if (is_success(e.result.code)) continue;
    EXPECT_EQ(e.result.code, PathCode::too_many_steps);
    EXPECT_GT(max_abs(e.result.x), 10.0);
    EXPECT_GT(std::abs(e.result.t), 1e-8);
    ++budgeted;
  }
  EXPECT_EQ(budgeted, 3);
  // Without the budget the same paths run into the endgame (more steps) and are at infinity there.
  SolveOptions unbudgeted = late;
  unbudgeted.tracker.divergence.large_norm = std::numeric_limits<double>::infinity();
  const Collected u = solve_all(f, {}, unbudgeted);
  EXPECT_EQ(u.summary.at_infinity, 3u);
}

// The stall test: the three diverging paths grow like a stable negative power of t (the valuation agrees
// with the growth between samples and with itself), so with a sample every step, a window of 4 and a
// ratio that no 4 steps reach, each is at infinity soon after passing large_norm, before the endgame, in
// fewer steps; the finite solution is kept. Asking for a steeper power than the paths have turns the
// test off for them.
TEST(Tracker, StallTestStopsPathsGrowingLikeAPowerAndKeepsTheFiniteOne) {
  const OneFiniteThreeAtInfinity f;
  const SolveOptions late = late_with_large_norm(100000);
  const Collected reference = solve_all(f, {}, late);
  SolveOptions stall = late;
  stall.tracker.divergence.stall_ratio = 0.01;
  stall.tracker.divergence.stall_window = 4;
  const Collected stalled = solve_all(f, {}, stall);
  SolveOptions steep = stall;
  steep.tracker.divergence.stall_valuation = -5;
  const Collected not_stalled = solve_all(f, {}, steep);
  for (const Collected* c : {&reference, &stalled, &not_stalled}) {
    EXPECT_EQ(c->summary.at_infinity, 3u);
    ASSERT_EQ(c->distinct.size(), 1u);
    EXPECT_LT(distance(c->distinct[0], {1.0, 1.0}), 1e-12);
  }
  EXPECT_LT(infinite_steps(stalled), infinite_steps(reference));
  EXPECT_EQ(infinite_steps(not_stalled), infinite_steps(reference));
  for (const Endpoint& e : stalled.endpoints) {
    if (e.result.code != PathCode::at_infinity) continue;
    EXPECT_GT(max_abs(e.result.x), 10.0);
    EXPECT_LT(max_abs(e.result.x), 1e3);
    EXPECT_GT(std::abs(e.result.t), 1e-8);  // before the endgame
  }
}

}  // namespace
}  // namespace sixbar::homotopy
