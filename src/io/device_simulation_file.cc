#include "io/device_simulation_file.h"

#include <cstdio>
#include <fstream>

#include "io/input_error.h"

namespace sixbar::io {

namespace {

Json vector_json(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json points_json(const std::vector<device::PointError>& points) {
  Json a = Json::array();
  for (const auto& p : points)
    a.push_back({{"i", p.index + 1}, {"theta", p.theta}, {"distance", p.distance},
                 {"simulated", vector_json(p.simulated)}, {"target", vector_json(p.target)},
                 {"psi", Json::array({p.psi[0], p.psi[1], p.psi[2], p.psi[3]})}});
  return a;
}

}  // namespace

void write_simulation_csv(const std::filesystem::path& path, const device::SimulationResult& result) {
  std::ofstream out(path);
  if (!out) throw InputError(path.string() + ": cannot write file");
  out << kSimulationColumns << '\n';
  char line[512];
  for (const device::SimulationRow& r : result.rows) {
    std::snprintf(line, sizeof line,
                  "%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n",
                  r.theta, r.psi[0], r.psi[1], r.psi[2], r.psi[3], r.f[0], r.f[1], r.f[2], r.f[3], r.wrist.x(),
                  r.wrist.y(), r.wrist.z(), r.tip.x(), r.tip.y(), r.tip.z());
    out << line;
  }
  if (!out) throw InputError(path.string() + ": write failed");
}

Json simulation_errors_to_json(const device::SimulationResult& r, const device::SimulationOptions& options) {
  Json j;
  for (trajectory::Joint joint : trajectory::kJoints) {
    const device::ErrorStats& e = r.joint_errors[static_cast<std::size_t>(joint)];
    j[std::string(1, trajectory::joint_letter(joint))] = {{"max", e.max}, {"rms", e.rms}};
  }
  j["wrist"] = {{"max", r.wrist.max}, {"rms", r.wrist.rms}, {"points", points_json(r.wrist_points)}};
  j["wingtip"] = {{"points", points_json(r.wingtip_points)}};
  j["completed"] = r.completed;
  Json events = Json::array();
  for (const auto& e : r.events)
    events.push_back({{"joint", std::string(1, trajectory::joint_letter(e.joint))},
                      {"kind", device::follow_event_name(e.kind)},
                      {"theta", e.theta},
                      {"phi", e.phi}});
  j["events"] = events;
  j["steps"] = options.steps;
  j["turns"] = options.turns;
  return j;
}

void write_simulation_errors(const std::filesystem::path& path, const device::SimulationResult& result,
                             const device::SimulationOptions& options) {
  save_json_file(path, simulation_errors_to_json(result, options));
}

}  // namespace sixbar::io
