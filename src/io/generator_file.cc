#include "io/generator_file.h"

#include <cstring>

#include "io/functions_file.h"
#include "mechanism/linkage.h"

namespace sixbar::io {

namespace {

bool require_bool(const Json& object, const char* name, const std::string& where) {
  const Json& v = require_field(object, name, where);
  if (!v.is_boolean()) throw InputError(where + "." + name + ": expected true or false");
  return v.get<bool>();
}

trajectory::Joint parse_joint(const Json& object, const std::string& where) {
  const std::string s = require_string(object, "joint", where);
  if (s.size() != 1 || s[0] < 'A' || s[0] > 'D')
    throw InputError(where + ".joint: expected \"A\", \"B\", \"C\" or \"D\", found \"" + s + "\"");
  return static_cast<trajectory::Joint>(s[0] - 'A');
}

}  // namespace

void refuse_unknown_keys(const Json& object, std::initializer_list<const char*> known, const std::string& where) {
  if (!object.is_object()) throw InputError(where + ": expected an object");
  for (const auto& [key, value] : object.items()) {
    bool found = false;
    for (const char* k : known) found = found || key == k;
    if (!found) throw InputError(where + ": unknown field '" + key + "'");
  }
}

GeneratorFile parse_generator(const Json& json, const std::string& origin) {
  refuse_unknown_keys(json, {"format", "joint", "linkage", "phi_start", "psi_start", "target", "tasks",
                             "crank_fully_rotates", "k", "defects", "structural_error",
                             "structural_error_at_tasks", "transmission", "link_length_ratio"},
                      origin);
  const std::string format = require_string(json, "format", origin);
  if (format != kGeneratorFormat)
    throw InputError(origin + ": format: expected \"" + kGeneratorFormat + "\", found \"" + format + "\"");
  GeneratorFile g;
  g.joint = parse_joint(json, origin);
  const Json& linkage = require_field(json, "linkage", origin);
  refuse_unknown_keys(linkage, {"C", "D", "F", "G", "H"}, origin + ": linkage");
  g.linkage = parse_linkage(linkage, origin + ": linkage");
  const std::string why = mechanism::degeneracy({g.linkage.C, g.linkage.D, g.linkage.F, g.linkage.G, g.linkage.H});
  if (!why.empty()) throw InputError(origin + ": linkage: degenerate linkage: " + why);
  g.phi_start = require_number(json, "phi_start", origin);
  g.psi_start = require_number(json, "psi_start", origin);
  g.target = parse_fourier_series(require_field(json, "target", origin), origin + ": target");
  const Json& tasks = require_field(json, "tasks", origin);
  refuse_unknown_keys(tasks, {"phi", "psi"}, origin + ": tasks");
  g.tasks = parse_tasks(tasks, origin + ": tasks");
  g.crank_fully_rotates = require_bool(json, "crank_fully_rotates", origin);
  g.k = require_integer(json, "k", origin);
  if (g.k < 0 || g.k > kTaskCount) throw InputError(origin + ": k: expected 0..11, found " + std::to_string(g.k));
  const Json& defects = require_field(json, "defects", origin);
  const std::string dw = origin + ": defects";
  refuse_unknown_keys(defects, {"circuit", "branch", "order", "unreached"}, dw);
  g.defects = {require_bool(defects, "circuit", dw), require_bool(defects, "branch", dw),
               require_bool(defects, "order", dw), require_integer(defects, "unreached", dw)};
  g.structural_error = require_number(json, "structural_error", origin);
  g.structural_error_at_tasks = require_number(json, "structural_error_at_tasks", origin);
  const Json& transmission = require_field(json, "transmission", origin);
  refuse_unknown_keys(transmission, {"min", "max"}, origin + ": transmission");
  g.transmission_min = require_number(transmission, "min", origin + ": transmission");
  g.transmission_max = require_number(transmission, "max", origin + ": transmission");
  g.link_length_ratio = require_number(json, "link_length_ratio", origin);
  return g;
}

GeneratorFile read_generator_file(const std::filesystem::path& path) {
  return parse_generator(load_json_file(path), path.string());
}

Json generator_to_json(const GeneratorFile& g) {
  return Json{{"format", kGeneratorFormat},
              {"joint", std::string(1, trajectory::joint_letter(g.joint))},
              {"linkage", linkage_to_json(g.linkage)},
              {"phi_start", g.phi_start},
              {"psi_start", g.psi_start},
              {"target", fourier_series_to_json(g.target)},
              {"tasks", tasks_to_json(g.tasks)},
              {"crank_fully_rotates", g.crank_fully_rotates},
              {"k", g.k},
              {"defects", {{"circuit", g.defects.circuit}, {"branch", g.defects.branch},
                           {"order", g.defects.order}, {"unreached", g.defects.unreached}}},
              {"structural_error", g.structural_error},
              {"structural_error_at_tasks", g.structural_error_at_tasks},
              {"transmission", {{"min", g.transmission_min}, {"max", g.transmission_max}}},
              {"link_length_ratio", g.link_length_ratio}};
}

void write_generator_file(const std::filesystem::path& path, const GeneratorFile& generator) {
  save_json_file(path, generator_to_json(generator));
}

}  // namespace sixbar::io
