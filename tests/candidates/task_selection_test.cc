#include "candidates/task_selection.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace sixbar::candidates {
namespace {

trajectory::FourierSeries wavy() { return trajectory::FourierSeries(0.3, {0.8, -0.2}, {0.5, 0.1}); }

TEST(TaskSelection, EqualSpacingSamplesTheFunctionFromPhiStart) {
  const auto f = wavy();
  TaskSelection s;
  s.phi_start = 1.25;
  const TaskSpec spec = choose_task_positions(trajectory::Joint::C, f, s);
  EXPECT_EQ(spec.joint, trajectory::Joint::C);
  EXPECT_DOUBLE_EQ(spec.psi_start, f.value(1.25));
  for (int j = 0; j < 11; ++j) {
    const double phi = 2 * std::numbers::pi * j / 11;
    EXPECT_NEAR(spec.tasks.phi[j], phi, 1e-15);
    EXPECT_NEAR(spec.tasks.psi[j], f.value(1.25 + phi) - f.value(1.25), 1e-14);
  }
  EXPECT_LT(task_target_mismatch(spec), 1e-14);
}

// Arc length of (phi, f(phi)) between two angles by Simpson's rule: a second method for the spacing.
double arc(const trajectory::FourierSeries& f, double a, double b) {
  constexpr int n = 2000;
  const double h = (b - a) / n;
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    s += w * std::hypot(1.0, f.derivative(a + i * h));
  }
  return s * h / 3;
}

TEST(TaskSelection, ArclengthSpacingCutsTheCurveIntoEqualLengths) {
  const auto f = wavy();
  TaskSelection s;
  s.spacing = Spacing::arclength;
  s.phi_start = 0.4;
  const TaskSpec spec = choose_task_positions(trajectory::Joint::A, f, s);
  const double total = arc(f, 0.4, 0.4 + 2 * std::numbers::pi);
  for (int j = 1; j < 11; ++j) {
    const double piece = arc(f, 0.4 + spec.tasks.phi[j - 1], 0.4 + spec.tasks.phi[j]);
    EXPECT_NEAR(piece, total / 11, 1e-5 * total) << "piece " << j;
  }
  // Points crowd where the function moves fast: the spacing is not the equal one.
  double spread = 0;
  for (int j = 1; j < 11; ++j) spread = std::max(spread, std::abs(spec.tasks.phi[j] - 2 * std::numbers::pi * j / 11));
  EXPECT_GT(spread, 0.05);
}

TEST(TaskSelection, ExplicitAnglesAreValidated) {
  TaskSelection s;
  s.spacing = Spacing::explicit_list;
  s.phi = {0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5};
  EXPECT_EQ(s.validate(), "");
  const TaskSpec spec = choose_task_positions(trajectory::Joint::B, wavy(), s);
  EXPECT_DOUBLE_EQ(spec.tasks.phi[4], 2.0);
  s.phi[3] = 0.9;
  EXPECT_NE(s.validate().find("increase"), std::string::npos);
  s.phi = {0, 1, 2};
  EXPECT_NE(s.validate().find("11"), std::string::npos);
  s.phi = {0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 6.5};
  EXPECT_NE(s.validate().find("one turn"), std::string::npos);
  EXPECT_THROW(choose_task_positions(trajectory::Joint::B, wavy(), s), std::invalid_argument);
  EXPECT_THROW(parse_spacing("chebyshev"), std::invalid_argument);
}

}  // namespace
}  // namespace sixbar::candidates
