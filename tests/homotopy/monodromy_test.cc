#include "homotopy/monodromy.h"

#include <random>

#include <gtest/gtest.h>

#include "homotopy/solve.h"
#include "cyclic_constants.h"

namespace sixbar::homotopy {
namespace {

using testing::CyclicWithConstants;
using testing::Dihedral;
using testing::start_pair;

// x^d + p0 x + p1: d roots for generic p.
class Trinomial final : public System {
 public:
  explicit Trinomial(int d) : d_(d) {}
  int num_variables() const override { return 1; }
  int num_parameters() const override { return 2; }
  std::vector<int> degrees() const override { return {d_}; }
  void evaluate(const Complex* x, const Complex* p, Complex* f, Complex* jx, Complex* jp) const override {
    eval(x, p, f, jx, jp);
  }
  void evaluate(const ComplexDD* x, const ComplexDD* p, ComplexDD* f, ComplexDD* jx, ComplexDD* jp) const override {
    eval(x, p, f, jx, jp);
  }

 private:
  template <typename T>
  void eval(const T* x, const T* p, T* f, T* jx, T* jp) const {
    T power(1.0);  // x^(d-1)
    for (int k = 1; k < d_; ++k) power = power * x[0];
    f[0] = power * x[0] + p[0] * x[0] + p[1];
    if (jx) jx[0] = T(static_cast<double>(d_)) * power + p[0];
    if (jp) jp[0] = x[0], jp[1] = T(1.0);
  }
  int d_;
};

// The running estimate: stopped halfway through a set of 240, it says about 240. Its recapture sample
// is fresh start pairs (a root on the unit circle, p0 random, p1 solved) tracked to the base; each lands
// on a known root with probability K/N (Lincoln-Petersen; 5 standard deviations of slack).
TEST(Monodromy, StartPairEstimateOfTheTotalIsUnbiasedMidway) {
  const int d = 240;
  Trinomial system(d);
  std::vector<Complex> x0{Complex(0.6, 0.8)}, p{Complex(0.3, -0.4), 0.0};
  Complex f;
  system.evaluate(x0.data(), p.data(), &f, nullptr, nullptr);
  p[1] = -f;
  MonodromyOptions options;
  options.threads = 2;
  options.target_orbits = d / 2;
  options.estimate_seconds = 1e-3;  // probe whenever no probe is out
  options.estimate_sample = 60;
  options.target_probe_returns = 120;  // two batches of probes, however the threads interleave
  options.tracker.step.max_first_correction = 1e-3;  // roots are 0.026 apart on the unit circle
  options.random_start_pair = [&](std::mt19937_64& rng, std::vector<Complex>& x, std::vector<Complex>& q) {
    std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
    std::normal_distribution<double> g;
    x[0] = std::polar(1.0, angle(rng));
    q[0] = Complex(g(rng), g(rng)) * 0.3;
    q[1] = 0.0;
    Complex value;
    system.evaluate(x.data(), q.data(), &value, nullptr, nullptr);
    q[1] = -value;
  };
  MonodromyResult result = solve_monodromy(system, p, {x0}, nullptr, options);
  ASSERT_EQ(result.status, MonodromyStatus::target_reached);
  const auto& s = result.statistics;
  ASSERT_GE(s.estimate_returns, 100u) << "the estimate did not come from probes";
  const double fraction = static_cast<double>(result.orbits) / d;
  const double sd = d * std::sqrt((1 - fraction) / (fraction * static_cast<double>(s.estimate_returns)));
  EXPECT_NEAR(s.estimated_orbits, d, 5 * sd + 5) << result.orbits << " known, " << s.estimate_returns << " probes";
  // Probes that find a new root hand it to the graph: every stored root is a root.
  for (std::size_t i = 0; i < result.orbits; ++i) {
    system.evaluate(&result.representatives[i], p.data(), &f, nullptr, nullptr);
    EXPECT_LT(std::abs(f), 1e-9);
  }
}

TEST(Monodromy, FindsEveryRootOfAUnivariatePolynomialFromOne) {
  Trinomial system(6);
  std::vector<Complex> x0{Complex(0.3, -0.8)}, p{Complex(0.7, 0.2), 0.0};
  Complex f;
  system.evaluate(x0.data(), p.data(), &f, nullptr, nullptr);
  p[1] = -f;
  MonodromyOptions options;
  options.threads = 2;
  MonodromyResult result = solve_monodromy(system, p, {x0}, nullptr, options);
  EXPECT_EQ(result.status, MonodromyStatus::saturated);
  ASSERT_EQ(result.orbits, 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    system.evaluate(&result.representatives[i], p.data(), &f, nullptr, nullptr);
    EXPECT_LT(std::abs(f), 1e-10);
  }
}

TEST(Monodromy, CyclicFiveWithDihedralGroupGivesSevenOrbitsOfTen) {
  CyclicWithConstants system(5);
  Dihedral group(5);
  auto [x0, p] = start_pair(system, 3);
  MonodromyOptions options;
  options.threads = 2;
  MonodromyResult result = solve_monodromy(system, p, {x0}, &group, options);
  EXPECT_EQ(result.status, MonodromyStatus::saturated);
  ASSERT_EQ(result.orbits, 7u);

  // Independent count: a total-degree solve of the same system finds 70 finite nonsingular solutions,
  // and each lies in the orbit of one representative.
  SolveOptions solve_options;
  solve_options.threads = 2;
  std::vector<std::vector<Complex>> finite;
  SolveSummary summary = solve_total_degree(system, p, solve_options, [&](const Endpoint& e) {
    if (e.result.code == PathCode::success) finite.push_back(e.result.x);
  });
  EXPECT_EQ(summary.nonsingular_finite, 70u) << "paths " << summary.paths << ", singular " << summary.singular
                                            << ", at infinity " << summary.at_infinity << ", failed " << summary.failed;
  std::vector<Complex> orbit(10 * 5);
  SolutionStore expanded(5, 1e-6);
  for (std::size_t r = 0; r < result.orbits; ++r) {
    ASSERT_TRUE(group.orbit(&result.representatives[5 * r], orbit.data()));
    for (int k = 0; k < 10; ++k) EXPECT_TRUE(expanded.insert(orbit.data() + 5 * k).second);
  }
  EXPECT_EQ(expanded.size(), 70u);
  for (const auto& x : finite) EXPECT_NE(expanded.find(x.data()), SolutionStore::npos);
}

TEST(Monodromy, ResumesFromACheckpointWithoutLosingSolutions) {
  CyclicWithConstants system(5);
  auto [x0, p] = start_pair(system, 5);
  auto checkpoint = std::filesystem::temp_directory_path() / ("sixbar-monodromy-" + std::to_string(::getpid()) + ".ckpt");
  MonodromyOptions options;
  options.threads = 1;
  options.checkpoint = checkpoint;
  options.target_orbits = 20;  // stop early, as a kill would
  MonodromyResult partial = solve_monodromy(system, p, {x0}, nullptr, options);
  EXPECT_EQ(partial.status, MonodromyStatus::target_reached);
  EXPECT_GE(partial.orbits, 20u);
  options.target_orbits = 0;
  MonodromyResult resumed = solve_monodromy(system, p, {}, nullptr, options, /*resume=*/true);
  EXPECT_EQ(resumed.status, MonodromyStatus::saturated);
  EXPECT_EQ(resumed.orbits, 70u);
  // Nothing found before the stop is lost.
  SolutionStore all(5, 1e-7);
  for (std::size_t i = 0; i < resumed.orbits; ++i) all.insert(&resumed.representatives[5 * i]);
  for (std::size_t i = 0; i < partial.orbits; ++i)
    EXPECT_NE(all.find(&partial.representatives[5 * i]), SolutionStore::npos);
  std::filesystem::remove(checkpoint);
}

// The loop graph's shape changes the paths per orbit, not the answer: two nodes joined by three arcs,
// three nodes by two, and the complete graph on four nodes all close at the 7 orbits of cyclic-5.
TEST(Monodromy, EveryUsableGraphShapeClosesAtTheSameCount) {
  CyclicWithConstants system(5);
  Dihedral group(5);
  auto [x0, p] = start_pair(system, 3);
  for (auto [nodes, per_pair] : {std::pair{2, 3}, std::pair{3, 2}, std::pair{4, 1}, std::pair{2, 5}}) {
    MonodromyOptions options;
    options.threads = 2;
    options.nodes = nodes;
    options.edges_per_pair = per_pair;
    MonodromyResult result = solve_monodromy(system, p, {x0}, &group, options);
    EXPECT_EQ(result.status, MonodromyStatus::saturated) << nodes << " nodes, " << per_pair << " per pair";
    EXPECT_EQ(result.orbits, 7u) << nodes << " nodes, " << per_pair << " per pair";
    EXPECT_EQ(result.statistics.edges, nodes * (nodes - 1) / 2 * per_pair);
  }
}

TEST(Monodromy, RefusesGraphsWithoutTwoLoopsOrWithTooManyEdgesAtANode) {
  EXPECT_EQ(monodromy_graph_problem(2, 3), "");
  EXPECT_EQ(monodromy_graph_problem(4, 1), "");
  EXPECT_NE(monodromy_graph_problem(3, 1), "");  // a triangle is one loop
  EXPECT_NE(monodromy_graph_problem(2, 2), "");  // so are two parallel arcs
  EXPECT_NE(monodromy_graph_problem(1, 3), "");
  EXPECT_NE(monodromy_graph_problem(4, 3), "");  // 9 edges at each node
  CyclicWithConstants system(5);
  auto [x0, p] = start_pair(system, 3);
  MonodromyOptions options;
  options.nodes = 3;
  options.edges_per_pair = 1;
  EXPECT_THROW(solve_monodromy(system, p, {x0}, nullptr, options), std::invalid_argument);
}

}  // namespace
}  // namespace sixbar::homotopy
