#pragma once
// The simulation of a device (paper §9, Fig. 9): the common crank turns K times in N steps a turn; each
// generator's output follows its assembly branch by continuation (branch_following.h), goes through its
// transmission to its chain joint, and the TRR chain's forward kinematics place the wrist W(theta) and the
// wingtip V(theta). The result holds every row and the errors against the target motion (docs/device.md).
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "device/branch_following.h"
#include "device/device.h"
#include "trajectory/joint_function_fit.h"

namespace sixbar::device {

struct SimulationOptions {
  int steps = 720;  // rows per crank turn
  int turns = 1;    // K
  FollowOptions follow;
};

inline constexpr int kMaxSimulationSteps = 200'000;  // steps * turns: rows keep every configuration (~0.5 kB)

// Empty when the options are usable, else a sentence naming the option ("steps must be >= 8").
std::string simulation_options_issue(const SimulationOptions& options);

struct TargetPoint {
  double theta = 0;  // the crank angle paired with the point (paper eq. 22)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

// What the simulated device is compared with. For the motion's device: the fitted joint functions, the
// discretized wrist path P_k and Table 1's W_i and V_i at their crank angles. A test may give any f.
struct SimulationTarget {
  std::array<std::function<double(double)>, 4> f;  // f_j(theta), indexed by Joint
  std::vector<Eigen::Vector3d> wrist_path;          // closed polygon (P_n joins P_1)
  std::vector<TargetPoint> wrist_points, wingtip_points;
};

// The target of a motion from its joint-function fit (which must have succeeded).
SimulationTarget simulation_target(const trajectory::Motion& motion, const trajectory::JointFunctionFit& fit);

struct SimulationRow {
  double theta = 0;                 // cumulative machine crank angle
  std::array<double, 4> psi{};      // joint angles psi_A..psi_D, through the transmissions
  std::array<double, 4> f{};        // the target f_A(theta)..f_D(theta)
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero(), tip = Eigen::Vector3d::Zero();
};

// One generator at one row: its crank angle and output on its own axes, and the configuration.
struct GeneratorSample {
  double phi = 0, psi = 0;
  mechanism::Configuration configuration;
  double transmission = 0;  // TransmissionAngle::worst()
};

struct SimulationEvent {
  Joint joint = Joint::A;
  FollowEventKind kind = FollowEventKind::kDeadPoint;
  double theta = 0;  // machine crank angle (negative: while turning from the assembly to theta = 0)
  double phi = 0;    // the generator's crank angle from its assembly configuration
};

struct ErrorStats {
  double max = 0, rms = 0;
};

struct PointError {
  int index = 0;  // i of W_i or V_i, 0-based
  double theta = 0;
  double distance = 0;
  Eigen::Vector3d simulated = Eigen::Vector3d::Zero(), target = Eigen::Vector3d::Zero();
  std::array<double, 4> psi{};  // the joint angles psi_A..psi_D there
};

struct SimulationResult {
  std::vector<SimulationRow> rows;
  std::array<std::vector<GeneratorSample>, 4> generators;  // one per row, indexed by Joint
  std::vector<SimulationEvent> events;  // where a generator stopped; the machine stops with it
  bool completed = false;               // all turns ran

  std::array<ErrorStats, 4> joint_errors;  // |psi_j - f_j| over the rows (wrapped to [0, pi])
  ErrorStats wrist;                         // distance of W(theta) from the target wrist path
  std::vector<PointError> wrist_points, wingtip_points;  // at the crank angles of W_i, V_i (first turn)
};

// Runs the device. Invalid options are the caller's to refuse (simulation_options_issue).
SimulationResult simulate(const Device& device, const SimulationTarget& target, const SimulationOptions& options = {});

// The joint angle of a unit for the output rotation psi: psi_start + sign ratio psi (the transmission).
double joint_angle(const GeneratorUnit& unit, double psi);

// The joints of a generator in a simulated configuration, placed in its layer (motion's units), for drawings.
mechanism::PlacedLinkage generator_pose(const GeneratorUnit& unit, const GeneratorSample& sample);

// The distance from p to the closed polygon through the points.
double distance_to_closed_path(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& path);

}  // namespace sixbar::device
