#include "io/linkage_file.h"

#include <cmath>

namespace sixbar::io {

namespace {

std::complex<double> parse_point(const Json& object, const char* name, const std::string& where) {
  const Json& value = require_field(object, name, where);
  const std::vector<double> xy = as_number_array(value, where + "." + name, 2);
  return {xy[0], xy[1]};
}

}  // namespace

LinkageJoints parse_linkage(const Json& json, const std::string& where) {
  if (!json.is_object()) throw InputError(where + ": expected an object with joints C, D, F, G, H");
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
  TaskList t;
  for (const char* name : {"phi", "psi"}) {
    const Json& value = require_field(json, name, where);
    if (!value.is_array() || value.size() != kTaskCount)
      throw InputError(where + "." + name + ": expected " + std::to_string(kTaskCount) + " task positions, found " +
                       (value.is_array() ? std::to_string(value.size()) : std::string("no array")));
    (std::string(name) == "phi" ? t.phi : t.psi) = as_number_array(value, where + "." + name, kTaskCount);
  }
  if (std::abs(t.phi[0]) > 1e-12 || std::abs(t.psi[0]) > 1e-12)
    throw InputError(where + ": the first task position must be (0, 0) (positions are displacements from the "
                     "first), found (" + std::to_string(t.phi[0]) + ", " + std::to_string(t.psi[0]) + ")");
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
