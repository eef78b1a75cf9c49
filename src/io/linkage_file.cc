#include "io/linkage_file.h"

#include <cmath>
#include <complex>
#include <cstdio>

namespace sixbar::io {

namespace {

// Joints farther than this from the ground pivots (|AB| = 1) are not a linkage: the position analysis
// would square distances of 1e308 into overflow and call the linkage "collinear".
constexpr double kMaxCoordinate = 1e6;

std::complex<double> parse_point(const Json& object, const char* name, const std::string& where) {
  const Json& value = require_field(object, name, where);
  const std::vector<double> xy = as_number_array(value, field_path(where, name), 2);
  if (!(std::abs(xy[0]) <= kMaxCoordinate && std::abs(xy[1]) <= kMaxCoordinate)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", xy[0], xy[1]);
    throw InputError(field_path(where, name) + ": " + buf + " lies farther than 1e6 from the ground pivots " +
                     "A = (0, 0), B = (1, 0): the linkage is scaled to |AB| = 1");
  }
  return {xy[0], xy[1]};
}

std::string task_text(const TaskList& t, std::size_t j) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g)", t.phi[j], t.psi[j]);
  return buf;
}

// Two task positions that are the same angles (modulo 2 pi) make the synthesis system degenerate: every
// path is tracked and none ends at a solution.
void check_distinct_tasks(const TaskList& t, const std::string& where) {
  constexpr double kSame = 1e-9;
  for (std::size_t i = 0; i < t.phi.size(); ++i)
    for (std::size_t j = i + 1; j < t.phi.size(); ++j) {
      const double d = std::abs(std::polar(1.0, t.phi[i]) - std::polar(1.0, t.phi[j])) +
                       std::abs(std::polar(1.0, t.psi[i]) - std::polar(1.0, t.psi[j]));
      if (d < kSame)
        throw InputError(where + ": task positions " + std::to_string(i + 1) + " " + task_text(t, i) + " and " +
                         std::to_string(j + 1) + " " + task_text(t, j) +
                         " are the same position (angles modulo 2 pi): the 11 positions must differ");
    }
}

}  // namespace

LinkageJoints parse_linkage(const Json& json, const std::string& where) {
  if (!json.is_object()) throw InputError(where + ": expected an object with joints C, D, F, G, H");
  require_known_fields(json, {"C", "D", "F", "G", "H"}, where);
  return {parse_point(json, "C", where), parse_point(json, "D", where), parse_point(json, "F", where),
          parse_point(json, "G", where), parse_point(json, "H", where)};
}

LinkageJoints load_linkage_file(const std::filesystem::path& path) {
  return parse_linkage(load_json_file(path), path.string());
}

Json linkage_to_json(const LinkageJoints& j) {
  auto point = [](std::complex<double> z) { return Json::array({z.real(), z.imag()}); };
  return Json{{"C", point(j.C)}, {"D", point(j.D)}, {"F", point(j.F)}, {"G", point(j.G)}, {"H", point(j.H)}};
}

void save_linkage_file(const std::filesystem::path& path, const LinkageJoints& joints) {
  save_json_file(path, linkage_to_json(joints));
}

TaskList parse_tasks(const Json& json, const std::string& where) {
  if (!json.is_object()) throw InputError(where + ": expected an object with arrays phi and psi");
  // The target's keys (docs/candidates.md) are read by parse_task_spec; a plain tasks file may carry them.
  require_known_fields(json, {"phi", "psi", "joint", "phi_start", "psi_start", "target"}, where);
  TaskList t;
  for (const char* name : {"phi", "psi"}) {
    const Json& value = require_field(json, name, where);
    if (!value.is_array() || value.size() != kTaskCount)
      throw InputError(field_path(where, name) + ": expected " + std::to_string(kTaskCount) + " task positions, found " +
                       (value.is_array() ? std::to_string(value.size()) : std::string("no array")));
    (std::string(name) == "phi" ? t.phi : t.psi) = as_number_array(value, field_path(where, name), kTaskCount);
  }
  if (std::abs(t.phi[0]) > 1e-12 || std::abs(t.psi[0]) > 1e-12)
    throw InputError(where + ": the first task position must be (0, 0) (positions are displacements from the "
                     "first), found " + task_text(t, 0));
  check_distinct_tasks(t, where);
  return t;
}

TaskList load_tasks_file(const std::filesystem::path& path) {
  return parse_tasks(load_json_file(path), path.string());
}

Json tasks_to_json(const TaskList& tasks) { return Json{{"phi", tasks.phi}, {"psi", tasks.psi}}; }

void save_tasks_file(const std::filesystem::path& path, const TaskList& tasks) {
  save_json_file(path, tasks_to_json(tasks));
}

}  // namespace sixbar::io
