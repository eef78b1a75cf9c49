#include "device/simulation.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "device_test_support.h"
#include "kinematics/trr_chain.h"

namespace sixbar::device {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

struct ExactDevice {
  Device device;
  SimulationTarget target;
  std::array<testing::PlantedGenerator, 4> planted;
};

// Four planted generators on the magpie chain, each asked to generate its own function.
ExactDevice exact_device() {
  ExactDevice e;
  std::array<GeneratorDesign, 4> designs;
  for (Joint j : trajectory::kJoints) {
    const auto i = static_cast<std::size_t>(j);
    e.planted[i] = testing::planted_generator(j);
    designs[i] = e.planted[i].design;
    e.target.f[i] = testing::exact_function(e.planted[i]);
  }
  PackagingOptions loose;
  loose.min_transmission = 0;  // planted linkages are random: only their kinematics is under test here
  e.device = package_device(testing::magpie_chain_motion(), designs, loose).device;
  return e;
}

TEST(Simulation, PlantedGeneratorsGenerateTheirOwnFunctionsToRoundOff) {
  const ExactDevice e = exact_device();
  ASSERT_FALSE(validate(e.device).has_value()) << validate(e.device)->item << ": " << validate(e.device)->what;
  SimulationOptions options;
  options.steps = 180;
  options.turns = 2;
  const SimulationResult r = simulate(e.device, e.target, options);
  ASSERT_TRUE(r.completed) << "stopped at theta " << r.events.front().theta;
  ASSERT_EQ(r.rows.size(), 360u);
  for (Joint j : trajectory::kJoints) {
    EXPECT_LT(r.joint_errors[std::size_t(j)].max, 1e-9) << trajectory::joint_letter(j);
    EXPECT_LE(r.joint_errors[std::size_t(j)].rms, r.joint_errors[std::size_t(j)].max);
  }
  // At the planted task positions theta_k = phi_start + phi_k the joint angle is psi_start + psi_k.
  for (Joint j : trajectory::kJoints) {
    const testing::PlantedGenerator& g = e.planted[std::size_t(j)];
    SimulationTarget at;
    at.f = e.target.f;
    for (int k = 0; k < 11; ++k)
      at.wrist_points.push_back({g.design.phi_start + g.tasks.phi[std::size_t(k)], Eigen::Vector3d::Zero()});
    const SimulationResult rt = simulate(e.device, at, options);
    ASSERT_EQ(rt.wrist_points.size(), 11u);
    for (const PointError& p : rt.wrist_points) {
      const double expected = g.design.psi_start + g.tasks.psi[std::size_t(p.index)];
      EXPECT_NEAR(mechanism::wrap_angle(p.psi[std::size_t(j)] - expected), 0.0, 1e-9)
          << trajectory::joint_letter(j) << " task " << p.index;
    }
  }
  // Wrist and wingtip: the chain's forward kinematics of the exact functions, row by row.
  double worst_wrist = 0, worst_tip = 0;
  for (const SimulationRow& row : r.rows) {
    const kinematics::TrrAngles q{row.f[0], row.f[1], row.f[2], row.f[3]};
    worst_wrist = std::max(worst_wrist, (row.wrist - kinematics::wrist_position(e.device.chain(), q.tr())).norm());
    worst_tip = std::max(worst_tip, (row.tip - kinematics::wingtip_position(e.device.chain(), q)).norm());
  }
  EXPECT_LT(worst_wrist, 1e-8);
  EXPECT_LT(worst_tip, 1e-8);
}

TEST(Simulation, TheTransmissionSignAndRatioEnterTheJointAngle) {
  ExactDevice e = exact_device();
  e.device[Joint::C].transmission.sign = -1;
  SimulationOptions options;
  options.steps = 90;
  const SimulationResult r = simulate(e.device, e.target, options);
  ASSERT_TRUE(r.completed);
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    const double psi = r.generators[2][k].psi;
    EXPECT_NEAR(r.rows[k].psi[2], e.device[Joint::C].psi_start - psi, 1e-12);
  }
  EXPECT_LT(r.joint_errors[0].max, 1e-9);
}

TEST(Simulation, DistanceToAClosedPathIsTheNearestEdge) {
  const std::vector<Eigen::Vector3d> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_NEAR(distance_to_closed_path({0.5, 0.5, 0}, square), 0.5, 1e-15);
  EXPECT_NEAR(distance_to_closed_path({-0.5, 0.5, 0}, square), 0.5, 1e-15);  // the closing edge P_n -> P_1
  EXPECT_NEAR(distance_to_closed_path({2, 2, 0}, square), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(distance_to_closed_path({0.3, 0, 2}, square), 2.0, 1e-15);
}

TEST(Simulation, OptionsOutOfRangeAreNamed) {
  SimulationOptions o;
  EXPECT_TRUE(simulation_options_issue(o).empty());
  o.steps = 3;
  EXPECT_NE(simulation_options_issue(o).find("steps"), std::string::npos);
  o.steps = 720;
  o.turns = 0;
  EXPECT_NE(simulation_options_issue(o).find("turns"), std::string::npos);
}

}  // namespace
}  // namespace sixbar::device

namespace sixbar::device {
namespace {

TEST(Simulation, ALockingGeneratorStopsTheMachineWithATypedEventAtItsCrankAngle) {
  ExactDevice e = exact_device();
  std::mt19937_64 rng(7);
  mechanism::FunctionAnalysis a;
  mechanism::Linkage l;
  do {
    l = mechanism::random_linkage(rng);
    a = mechanism::analyze_function_generator(l);
  } while (a.working_branch < 0 || a.crank_fully_rotates);
  e.device[Joint::C].linkage = l;
  const SimulationResult r = simulate(e.device, e.target, {});
  EXPECT_FALSE(r.completed);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].joint, Joint::C);
  EXPECT_EQ(r.events[0].kind, FollowEventKind::kDeadPoint);
  // The event's crank angle is where the working branch ends (its turning point), on the machine's axis.
  const mechanism::Branch& w = a.turn.branches[std::size_t(a.working_branch)];
  EXPECT_NEAR(std::remainder(r.events[0].phi - w.phi.back(), kTwoPi), 0.0, 1e-6);
  EXPECT_NEAR(std::remainder(r.events[0].theta - e.device[Joint::C].phi_start - r.events[0].phi, kTwoPi), 0.0, 1e-9);
  // Rows stop before it.
  if (!r.rows.empty()) {
    EXPECT_LE(r.rows.back().theta, r.events[0].theta + 1e-12);
  }
}

}  // namespace
}  // namespace sixbar::device
