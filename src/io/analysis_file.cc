#include "io/analysis_file.h"

namespace sixbar::io {
namespace {

Json branch_json(const mechanism::Branch& b) {
  return Json{{"phi", b.phi},         {"psi", b.psi},         {"closed", b.closed},
              {"turns", b.turns},     {"circuit", b.circuit}, {"start_turning_point", b.start_turning_point},
              {"end_turning_point", b.end_turning_point}};
}

// The defects and errors at the task positions (null fields without tasks).
void add_tasks(Json& json, const mechanism::FunctionAnalysis& a, const mechanism::TaskPositions* tasks) {
  if (!tasks) {
    json["task_points_reached"] = nullptr;
    json["defects"] = nullptr;
    return;
  }
  json["task_points_reached"] = a.task_points_reached;
  json["defects"] = {{"circuit", a.defects.circuit},
                     {"branch", a.defects.branch},
                     {"order", a.defects.order},
                     {"unreached", a.defects.unreached}};
  json["structural_error_at_tasks"] = a.structural_error_at_tasks;
  // Against the target function over the working branch when one is given, else at the task points.
  json["structural_error"] = a.structural_error ? *a.structural_error : a.structural_error_at_tasks;
  if (a.structural_error) json["structural_error_phi"] = a.structural_error_phi;
  Json list = Json::array();
  for (int j = 0; j < mechanism::kTaskPositions; ++j) {
    const auto& t = a.tasks[std::size_t(j)];
    list.push_back({{"phi", tasks->phi[j]},
                    {"psi", tasks->psi[j]},
                    {"reached", t.reached},
                    {"branch", t.branch},
                    {"circuit", t.circuit},
                    {"psi_error", t.psi_error}});
  }
  json["tasks"] = list;
}

}  // namespace

Json analysis_to_json(const LinkageJoints& linkage, const mechanism::FunctionAnalysis& a,
                      const mechanism::TaskPositions* tasks) {
  Json json;
  json["linkage"] = linkage_to_json(linkage);
  json["crank_fully_rotates"] = a.crank_fully_rotates;
  json["working_branch"] = a.working_branch;
  json["num_circuits"] = a.turn.num_circuits;
  add_tasks(json, a, tasks);
  json["transmission_angle"] = {{"min", a.transmission.min},     {"max", a.transmission.max},
                                {"min_G", a.transmission.min_G}, {"max_G", a.transmission.max_G},
                                {"min_H", a.transmission.min_H}, {"max_H", a.transmission.max_H},
                                {"unit", "rad"}};
  json["link_length_ratio"] = a.link_length_ratio;
  json["footprint"] = {{"x_min", a.footprint.x_min}, {"x_max", a.footprint.x_max}, {"y_min", a.footprint.y_min},
                       {"y_max", a.footprint.y_max}, {"width", a.footprint.width()}, {"height", a.footprint.height()}};
  Json branches = Json::array();
  for (const auto& b : a.turn.branches) branches.push_back(branch_json(b));
  json["branches"] = branches;
  Json turning = Json::array();
  for (const auto& tp : a.turn.turning_points) turning.push_back({{"phi", tp.phi}, {"psi", tp.psi}});
  json["turning_points"] = turning;
  return json;
}

void write_analysis_file(const std::filesystem::path& path, const LinkageJoints& linkage,
                         const mechanism::FunctionAnalysis& analysis, const mechanism::TaskPositions* tasks) {
  save_json_file(path, analysis_to_json(linkage, analysis, tasks));
}

}  // namespace sixbar::io
