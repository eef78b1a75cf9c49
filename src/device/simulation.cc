#include "device/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "kinematics/trr_chain.h"
#include "mechanism/crank_turn.h"

namespace sixbar::device {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// A crank angle the simulation stops at: a row of the table, or the crank angle of W_i / V_i.
struct Station {
  double theta = 0;
  int row = -1;    // index of the row, or -1
  int point = -1;  // index of the target point, or -1
};

std::vector<Station> stations(const SimulationTarget& target, const SimulationOptions& options) {
  std::vector<Station> out;
  const int rows = options.steps * options.turns;
  for (int k = 0; k < rows; ++k) out.push_back({kTwoPi * k / options.steps, k, -1});
  const std::size_t points = std::max(target.wrist_points.size(), target.wingtip_points.size());
  for (std::size_t i = 0; i < points; ++i) {
    const double theta = i < target.wrist_points.size() ? target.wrist_points[i].theta : target.wingtip_points[i].theta;
    out.push_back({std::fmod(std::fmod(theta, kTwoPi) + kTwoPi, kTwoPi), -1, int(i)});
  }
  std::stable_sort(out.begin(), out.end(), [](const Station& a, const Station& b) { return a.theta < b.theta; });
  return out;
}

// The generator's crank angle at machine angle theta, on the turn reached forward from its assembly.
struct CrankOffset {
  double offset = 0;  // phi = theta + offset
};
CrankOffset crank_offset(const GeneratorUnit& unit) {
  // phi at theta = 0 is -phi_start (docs/generator-file.md: theta = phi_start + phi), taken on the first
  // turn at or after the assembly.
  const double ahead = std::fmod(-unit.phi_start - unit.assembly.phi, kTwoPi);
  return {unit.assembly.phi + (ahead < 0 ? ahead + kTwoPi : ahead)};
}

struct Machine {
  std::array<std::unique_ptr<BranchFollower>, 4> followers;
  std::array<CrankOffset, 4> offsets;
};

// Moves every generator to machine angle theta; records the first stop as an event.
bool advance_all(const Device& device, Machine& m, double theta, SimulationResult& out) {
  for (Joint j : trajectory::kJoints) {
    const auto i = static_cast<std::size_t>(j);
    if (m.followers[i]->advance_to(theta + m.offsets[i].offset)) continue;
    const FollowEvent& e = *m.followers[i]->event();
    out.events.push_back({j, e.kind, e.phi - m.offsets[i].offset, e.phi - device[j].assembly.phi});
    return false;
  }
  return true;
}

void accumulate(ErrorStats& s, double e, std::size_t* count) {
  s.max = std::max(s.max, e);
  s.rms += e * e;
  ++*count;
}

void finish(ErrorStats& s, std::size_t count) { s.rms = count ? std::sqrt(s.rms / double(count)) : 0; }

void record_point(const SimulationTarget& target, int i, const SimulationRow& row, SimulationResult& out) {
  const auto k = std::size_t(i);
  if (k < target.wrist_points.size()) {
    const Eigen::Vector3d& w = target.wrist_points[k].point;
    out.wrist_points.push_back({i, row.theta, (row.wrist - w).norm(), row.wrist, w, row.psi});
  }
  if (k < target.wingtip_points.size()) {
    const Eigen::Vector3d& v = target.wingtip_points[k].point;
    out.wingtip_points.push_back({i, row.theta, (row.tip - v).norm(), row.tip, v, row.psi});
  }
}

}  // namespace

std::string simulation_options_issue(const SimulationOptions& o) {
  if (o.steps < 8) return "steps must be >= 8, found " + std::to_string(o.steps);
  if (o.turns < 1) return "turns must be >= 1, found " + std::to_string(o.turns);
  if (static_cast<long long>(o.steps) * o.turns > kMaxSimulationSteps)
    return "steps * turns must be <= " + std::to_string(kMaxSimulationSteps);
  return {};
}

SimulationTarget simulation_target(const trajectory::Motion& motion, const trajectory::JointFunctionFit& fit) {
  SimulationTarget t;
  for (Joint j : trajectory::kJoints) {
    const trajectory::FourierSeries f = fit.functions[j];
    t.f[static_cast<std::size_t>(j)] = [f](double theta) { return f.value(theta); };
  }
  t.wrist_path = fit.samples.points;
  for (std::size_t i = 0; i < motion.wrist.size(); ++i) {
    const double theta = fit.samples.phi[fit.samples.vertex_index[i]];  // paper eq. 22, as `sixbar fit`
    t.wrist_points.push_back({theta, motion.wrist[i]});
    if (i < motion.wingtip.size()) t.wingtip_points.push_back({theta, motion.wingtip[i]});
  }
  return t;
}

double joint_angle(const GeneratorUnit& unit, double psi) {
  return unit.psi_start + unit.transmission.sign * unit.transmission.ratio * psi;
}

mechanism::PlacedLinkage generator_pose(const GeneratorUnit& unit, const GeneratorSample& sample) {
  const mechanism::Configuration& c = sample.configuration;
  const mechanism::Linkage m = mechanism::moved(unit.linkage, std::polar(1.0, sample.phi), c.R, c.S);  // eq. 27-28
  return mechanism::place(m, unit.world());
}

double distance_to_closed_path(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& path) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Eigen::Vector3d& a = path[k];
    const Eigen::Vector3d& b = path[(k + 1) % path.size()];
    const Eigen::Vector3d d = b - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * d - p).norm());
  }
  return best;
}

SimulationResult simulate(const Device& device, const SimulationTarget& target, const SimulationOptions& options) {
  SimulationResult out;
  Machine m;
  for (Joint j : trajectory::kJoints) {
    const auto i = static_cast<std::size_t>(j);
    m.followers[i] = std::make_unique<BranchFollower>(device[j].linkage, device[j].assembly, options.follow);
    m.offsets[i] = crank_offset(device[j]);
  }
  std::array<std::size_t, 4> joint_count{};
  std::size_t wrist_count = 0;
  for (const Station& s : stations(target, options)) {
    if (!advance_all(device, m, s.theta, out)) break;
    SimulationRow row;
    row.theta = s.theta;
    for (Joint j : trajectory::kJoints) {
      const auto i = static_cast<std::size_t>(j);
      row.psi[i] = joint_angle(device[j], m.followers[i]->state().psi);
      row.f[i] = target.f[i] ? target.f[i](s.theta) : std::numeric_limits<double>::quiet_NaN();
    }
    const kinematics::TrrAngles q{row.psi[0], row.psi[1], row.psi[2], row.psi[3]};
    row.wrist = kinematics::wrist_position(device.chain(), q.tr());
    row.tip = kinematics::wingtip_position(device.chain(), q);
    if (s.point >= 0) record_point(target, s.point, row, out);
    if (s.row < 0) continue;
    for (Joint j : trajectory::kJoints) {
      const auto i = static_cast<std::size_t>(j);
      const FollowState& st = m.followers[i]->state();
      out.generators[i].push_back({st.phi, st.psi, st.configuration,
                                   transmission_angle(device[j].linkage, st.phi, st.configuration).worst()});
      if (target.f[i]) accumulate(out.joint_errors[i], std::abs(mechanism::wrap_angle(row.psi[i] - row.f[i])), &joint_count[i]);
    }
    if (!target.wrist_path.empty()) accumulate(out.wrist, distance_to_closed_path(row.wrist, target.wrist_path), &wrist_count);
    out.rows.push_back(row);
  }
  out.completed = out.events.empty();
  for (std::size_t i = 0; i < 4; ++i) finish(out.joint_errors[i], joint_count[i]);
  finish(out.wrist, wrist_count);
  return out;
}

}  // namespace sixbar::device
