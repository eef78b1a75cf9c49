#include "io/task_spec_file.h"

#include <cmath>

#include "io/functions_file.h"
#include "io/linkage_file.h"

namespace sixbar::io {

trajectory::Joint parse_joint(const std::string& letter, const std::string& where) {
  if (letter.size() != 1 || letter[0] < 'A' || letter[0] > 'D')
    throw InputError(where + ": expected a joint A, B, C or D, found '" + letter + "'");
  return static_cast<trajectory::Joint>(letter[0] - 'A');
}

Json task_spec_to_json(const candidates::TaskSpec& spec) {
  TaskList list;
  list.phi.assign(spec.tasks.phi.begin(), spec.tasks.phi.end());
  list.psi.assign(spec.tasks.psi.begin(), spec.tasks.psi.end());
  Json json = tasks_to_json(list);
  json["joint"] = std::string(1, trajectory::joint_letter(spec.joint));
  json["phi_start"] = spec.phi_start;
  json["psi_start"] = spec.psi_start;
  json["target"] = fourier_series_to_json(spec.target);
  return json;
}

void save_task_spec_file(const std::filesystem::path& path, const candidates::TaskSpec& spec) {
  save_json_file(path, task_spec_to_json(spec));
}

candidates::TaskSpec parse_task_spec(const Json& json, const std::string& where) {
  const TaskList list = parse_tasks(json, where);
  if (!has_field(json, "target"))
    throw InputError(where + ": no 'target': the structural error over the turn needs the target function "
                     "(write the file with `sixbar tasks`, or add \"target\", \"joint\", \"phi_start\", \"psi_start\")");
  candidates::TaskSpec spec;
  spec.joint = parse_joint(require_string(json, "joint", where), where + ": joint");
  spec.phi_start = require_number(json, "phi_start", where);
  spec.psi_start = require_number(json, "psi_start", where);
  spec.target = parse_fourier_series(json.at("target"), where + ": target");
  for (int j = 0; j < mechanism::kTaskPositions; ++j) {
    spec.tasks.phi[j] = list.phi[static_cast<std::size_t>(j)];
    spec.tasks.psi[j] = list.psi[static_cast<std::size_t>(j)];
  }
  const double f0 = spec.target.value(spec.phi_start);
  if (!std::isfinite(f0)) throw InputError(where + ": target: not finite at phi_start");
  if (std::abs(f0 - spec.psi_start) > 1e-9 * (1 + std::abs(f0)))
    throw InputError(where + ": psi_start: expected the target at phi_start, " + std::to_string(f0) + ", found " +
                     std::to_string(spec.psi_start));
  return spec;
}

candidates::TaskSpec load_task_spec_file(const std::filesystem::path& path) {
  return parse_task_spec(load_json_file(path), path.string());
}

}  // namespace sixbar::io
