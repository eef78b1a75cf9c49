#include "mechanism/function_analysis.h"

#include <random>

#include <gtest/gtest.h>

#include "mechanism/newton.h"
#include "support/planting.h"
#include "mechanism/symmetry.h"
#include "test_support.h"

namespace sixbar::mechanism {
namespace {

constexpr double kTwoPi = 6.283185307179586;

TEST(OrderedTaskCount, KnownSequences) {
  EXPECT_EQ(ordered_task_count({0.1, 0.2, 0.3, 0.4}, 0), 4);
  EXPECT_EQ(ordered_task_count({0.4, 0.3, 0.2, 0.1}, 0), 4);  // the crank may turn the other way
  EXPECT_EQ(ordered_task_count({0.1, 0.3, 0.2, 0.4}, 0), 3);
  EXPECT_EQ(ordered_task_count({5.0, 6.0, 0.5, 1.0}, kTwoPi), 4);  // once around a closed branch
  EXPECT_EQ(ordered_task_count({5.0, 6.0, 0.5, 1.0}, 0), 2);      // an open branch cannot wrap
  EXPECT_EQ(ordered_task_count({}, 0), 0);
}

// Issue 4, item 7: planted linkages are 11-point mechanisms with zero structural error at their task
// points; E = 0 for them and their 5 orbit mates; Newton from a perturbed start returns.
TEST(PlantedSolutions, ElevenPointMechanismsFoundAgain) {
  std::mt19937_64 rng(61);
  SynthesisSystem system;
  for (int trial = 0; trial < 6; ++trial) {
    const auto planted = plant_task(rng);
    ASSERT_TRUE(planted.has_value());
    const TaskPositions& tasks = planted->tasks;
    EXPECT_EQ(tasks.phi[0], 0.0);
    EXPECT_EQ(tasks.psi[0], 0.0);
    const Parameters p = task_parameters(tasks);
    const Orbit members = orbit(planted->linkage.unknowns());
    for (const Unknowns& y : members) EXPECT_LT(relative_residual(y, p), 1e-10);
    // Newton from a perturbed start returns to the linkage. Real tasks are ill-conditioned (docs/equations.md §7,
    // condition numbers up to 1e11), so double Newton gets the residual to round-off and double-double
    // Newton gets x itself back to full double accuracy.
    const Unknowns exact = planted->linkage.unknowns();
    Unknowns x = exact;
    for (auto& v : x) v += testing::random_complex(rng, 1e-6);
    const NewtonResult r = newton_refine(system, p.data(), x.data());
    EXPECT_EQ(r.code, NewtonCode::converged);
    EXPECT_LT(relative_residual(x, p), 1e-11);
    std::array<homotopy::ComplexDD, 10> xdd;
    std::array<homotopy::ComplexDD, 40> pdd;
    for (int k = 0; k < 10; ++k) xdd[k] = x[k];
    for (int l = 0; l < 40; ++l) pdd[l] = p[l];
    NewtonOptions dd_options;
    dd_options.step_tolerance = 1e-28;
    EXPECT_EQ(newton_refine(system, pdd.data(), xdd.data(), dd_options).code, NewtonCode::converged);
    // The task was computed in double, so its exact solution sits within cond * eps of the linkage; from
    // the linkage itself, double-double Newton finds that same solution.
    std::array<homotopy::ComplexDD, 10> from_linkage;
    for (int k = 0; k < 10; ++k) from_linkage[k] = exact[k];
    EXPECT_EQ(newton_refine(system, pdd.data(), from_linkage.data(), dd_options).code, NewtonCode::converged);
    double same = 0, shift = 0;
    for (int k = 0; k < 10; ++k) {
      same = std::max(same, double(homotopy::abs(xdd[k] - from_linkage[k])));
      shift = std::max(shift, std::abs(homotopy::to_double(from_linkage[k]) - exact[k]));
    }
    EXPECT_LT(same, 1e-20);
    EXPECT_LT(shift, 1e-4);

    const FunctionAnalysis a = analyze_function_generator(planted->linkage, &tasks);
    EXPECT_TRUE(a.crank_fully_rotates);
    EXPECT_EQ(a.task_points_reached, 11);
    EXPECT_FALSE(a.defects.circuit || a.defects.branch || a.defects.order);
    EXPECT_EQ(a.defects.unreached, 0);
    EXPECT_LT(a.structural_error_at_tasks, 1e-9);
    EXPECT_EQ(a.task_points_branch, a.working_branch);
    // Its own motion as the target: zero structural error over the whole turn.
    const TargetFunction self{output_function(planted->linkage, planted->analysis), 0.0};
    const FunctionAnalysis s = analyze_function_generator(planted->linkage, &tasks, &self);
    ASSERT_TRUE(s.structural_error.has_value());
    EXPECT_LT(*s.structural_error, 1e-9);
    EXPECT_GE(a.transmission.min, 0.0);
    EXPECT_LE(a.transmission.max, 3.1415926535897932);
    EXPECT_GE(a.link_length_ratio, 1.0);
    EXPECT_GT(a.footprint.width(), 0.0);
  }
}

// Swapping the order of two task positions, or moving one onto another circuit, is detected.
TEST(FunctionAnalysis, DefectsAreDetected) {
  std::mt19937_64 rng(62);
  int checked_circuit = 0;
  for (int trial = 0; trial < 30 && checked_circuit < 2; ++trial) {
    const auto planted = plant_task(rng);
    ASSERT_TRUE(planted.has_value());
    TaskPositions swapped = planted->tasks;
    std::swap(swapped.phi[4], swapped.phi[5]);  // positions 4 and 5 are now met out of order
    std::swap(swapped.psi[4], swapped.psi[5]);
    const FunctionAnalysis order = analyze_function_generator(planted->linkage, &swapped);
    EXPECT_TRUE(order.defects.order);
    EXPECT_FALSE(order.defects.circuit);
    EXPECT_EQ(order.task_points_reached, 10);

    // A second circuit: move task 5 onto another real configuration at the same phi.
    const FunctionAnalysis& own = planted->analysis;
    TaskPositions moved_task = planted->tasks;
    const Positions at = solve_positions(planted->linkage, moved_task.phi[5]);
    for (int k = 0; k < at.count; ++k) {
      const Configuration& c = at.configurations[k];
      if (!c.is_real || std::abs(wrap_angle(c.psi() - moved_task.psi[5])) < 1e-6) continue;
      const BranchLocation where = locate(own.turn, planted->linkage, moved_task.phi[5], c.psi());
      if (own.turn.branches[where.branch].circuit == own.turn.branches[own.working_branch].circuit) continue;
      moved_task.psi[5] = c.psi();
      const FunctionAnalysis circuit = analyze_function_generator(planted->linkage, &moved_task);
      EXPECT_TRUE(circuit.defects.circuit);
      EXPECT_EQ(circuit.task_points_reached, 10);
      EXPECT_GT(circuit.structural_error_at_tasks, 1e-3);
      ++checked_circuit;
      break;
    }
  }
  EXPECT_GE(checked_circuit, 1);
}

TEST(FunctionAnalysis, UnreachedTaskPosition) {
  std::mt19937_64 rng(63);
  const auto planted = plant_task(rng);
  ASSERT_TRUE(planted.has_value());
  TaskPositions off = planted->tasks;
  off.psi[3] += 0.3;  // generically no configuration has this psi at phi_3
  const FunctionAnalysis a = analyze_function_generator(planted->linkage, &off);
  EXPECT_FALSE(a.tasks[3].reached);
  EXPECT_EQ(a.defects.unreached, 1);
  EXPECT_NEAR(a.structural_error_at_tasks, 0.3, 1e-9);
  EXPECT_EQ(a.task_points_reached, 10);
}

TEST(TaskPositions, FromFunctionAreDisplacements) {
  const auto f = [](double phi) { return 0.5 + 0.3 * std::sin(phi) + 0.1 * std::cos(2 * phi); };
  const TaskPositions t = task_positions_from_function(f, TaskSampling{1.0, {}});
  for (int j = 0; j < kTaskPositions; ++j) {
    EXPECT_NEAR(t.phi[j], kTwoPi * j / 11, 1e-14);
    EXPECT_NEAR(t.psi[j], f(1.0 + t.phi[j]) - f(1.0), 1e-14);
  }
  std::vector<double> list = {0.2, 0.5, 0.9, 1.4, 2.0, 2.2, 2.9, 3.5, 4.0, 5.1, 6.0};
  const TaskPositions u = task_positions_from_function(f, TaskSampling{0.0, list});
  EXPECT_NEAR(u.phi[10], 5.8, 1e-14);
  EXPECT_NEAR(u.psi[10], f(6.0) - f(0.2), 1e-14);
  const Parameters p = task_parameters(u);
  EXPECT_NEAR(std::abs(p[index_Q(10)] - std::polar(1.0, 5.8)), 0, 1e-15);
  EXPECT_NEAR(std::abs(p[index_Sb(3)] * p[index_S(3)] - 1.0), 0, 1e-15);
}

}  // namespace
}  // namespace sixbar::mechanism
