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

LinkageJoints parse_checked_linkage(const Json& json, const std::string& where) {
  refuse_unknown_keys(json, {"C", "D", "F", "G", "H"}, where);
  const LinkageJoints l = parse_linkage(json, where);
  const std::string why = mechanism::degeneracy({l.C, l.D, l.F, l.G, l.H});
  if (!why.empty()) throw InputError(where + ": degenerate linkage: " + why);
  return l;
}

// "transmission": {"min", "max"} of `json`, in radians.
void parse_transmission(const Json& json, const std::string& where, double* min, double* max) {
  const Json& transmission = require_field(json, "transmission", where);
  refuse_unknown_keys(transmission, {"min", "max"}, where + ": transmission");
  *min = require_number(transmission, "min", where + ": transmission");
  *max = require_number(transmission, "max", where + ": transmission");
}

GeneratorRefinement parse_refinement(const Json& json, const std::string& where) {
  refuse_unknown_keys(json, {"linkage", "phi_start", "psi_start", "structural_error", "rms_error", "transmission",
                             "link_length_ratio", "meets", "iterations"},
                      where);
  GeneratorRefinement r;
  r.linkage = parse_checked_linkage(require_field(json, "linkage", where), where + ": linkage");
  r.phi_start = require_number(json, "phi_start", where);
  r.psi_start = require_number(json, "psi_start", where);
  r.structural_error = require_number(json, "structural_error", where);
  r.rms_error = require_number(json, "rms_error", where);
  parse_transmission(json, where, &r.transmission_min, &r.transmission_max);
  r.link_length_ratio = require_number(json, "link_length_ratio", where);
  r.iterations = require_integer(json, "iterations", where);
  const Json& meets = require_field(json, "meets", where);
  const std::string mw = where + ": meets";
  refuse_unknown_keys(meets, {"phi", "psi"}, mw);
  for (const char* name : {"phi", "psi"}) {
    const Json& v = require_field(meets, name, mw);
    if (!v.is_array() || v.empty()) throw InputError(mw + "." + name + ": expected a non-empty array of angles");
    (std::string(name) == "phi" ? r.meet_phi : r.meet_psi) = as_number_array(v, mw + "." + name);
  }
  if (r.meet_phi.size() != r.meet_psi.size())
    throw InputError(mw + ": phi and psi differ in length (" + std::to_string(r.meet_phi.size()) + " and " +
                     std::to_string(r.meet_psi.size()) + ")");
  if (r.meet_phi[0] != 0 || r.meet_psi[0] != 0) throw InputError(mw + ": the first meeting point must be (0, 0)");
  for (std::size_t i = 1; i < r.meet_phi.size(); ++i)
    if (!(r.meet_phi[i] > r.meet_phi[i - 1]))
      throw InputError(mw + ".phi[" + std::to_string(i) + "]: expected angles increasing from 0");
  return r;
}

Json refinement_to_json(const GeneratorRefinement& r) {
  return Json{{"linkage", linkage_to_json(r.linkage)},
              {"phi_start", r.phi_start},
              {"psi_start", r.psi_start},
              {"structural_error", r.structural_error},
              {"rms_error", r.rms_error},
              {"transmission", {{"min", r.transmission_min}, {"max", r.transmission_max}}},
              {"link_length_ratio", r.link_length_ratio},
              {"meets", {{"phi", r.meet_phi}, {"psi", r.meet_psi}}},
              {"iterations", r.iterations}};
}

}  // namespace

GeneratorFile parse_generator(const Json& json, const std::string& origin) {
  refuse_unknown_keys(json, {"format", "joint", "linkage", "phi_start", "psi_start", "target", "tasks",
                             "crank_fully_rotates", "k", "defects", "structural_error",
                             "structural_error_at_tasks", "transmission", "link_length_ratio", "refined"},
                      origin);
  const std::string format = require_string(json, "format", origin);
  if (format != kGeneratorFormat)
    throw InputError(origin + ": format: expected \"" + kGeneratorFormat + "\", found \"" + format + "\"");
  GeneratorFile g;
  g.joint = parse_joint(json, origin);
  g.linkage = parse_checked_linkage(require_field(json, "linkage", origin), origin + ": linkage");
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
  parse_transmission(json, origin, &g.transmission_min, &g.transmission_max);
  g.link_length_ratio = require_number(json, "link_length_ratio", origin);
  if (json.contains("refined")) g.refined = parse_refinement(json["refined"], origin + ": refined");
  return g;
}

GeneratorFile read_generator_file(const std::filesystem::path& path) {
  return parse_generator(load_json_file(path), path.string());
}

Json generator_to_json(const GeneratorFile& g) {
  Json json{{"format", kGeneratorFormat},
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
  if (g.refined) json["refined"] = refinement_to_json(*g.refined);
  return json;
}

void write_generator_file(const std::filesystem::path& path, const GeneratorFile& generator) {
  save_json_file(path, generator_to_json(generator));
}

}  // namespace sixbar::io
