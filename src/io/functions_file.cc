#include "io/functions_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "io/output_folder.h"

#include "io/motion_file.h"

namespace sixbar::io {

namespace {

constexpr double kMaxJointAngle = 1e6;  // radians; far beyond any joint, far below overflow

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

}  // namespace


Json fourier_series_to_json(const trajectory::FourierSeries& f) {
  return Json{{"order", f.order()}, {"constant", f.constant()}, {"cos", f.a()}, {"sin", f.b()}};
}

trajectory::FourierSeries parse_fourier_series(const Json& f, const std::string& where) {
  if (!f.is_object()) throw InputError(where + ": expected an object {\"order\", \"constant\", \"cos\", \"sin\"}");
  require_known_fields(f, {"order", "constant", "cos", "sin"}, where);
  const int order = require_integer(f, "order", where);
  if (order < 0) throw InputError(where + ".order: must be >= 0, found " + std::to_string(order));
  const double constant = require_number(f, "constant", where);
  std::vector<double> a = as_number_array(require_field(f, "cos", where), where + ".cos", order);
  std::vector<double> b = as_number_array(require_field(f, "sin", where), where + ".sin", order);
  // |f(phi)| <= |constant| + sum |a_m| + |b_m|: bounded so that every value, derivative and error
  // computed from it stays finite (1e308 coefficients gave "structural error 0" and NaN drawings).
  double bound = std::abs(constant);
  for (std::size_t m = 0; m < a.size(); ++m) bound += std::abs(a[m]) + std::abs(b[m]);
  if (!(bound <= kMaxJointAngle))
    throw InputError(where + ": |constant| + sum of |cos| and |sin| is " + format_number(bound) +
                     " rad: a joint function must stay within " + format_number(kMaxJointAngle) + " rad");
  return trajectory::FourierSeries(constant, std::move(a), std::move(b));
}

Json functions_to_json(const trajectory::JointFunctions& functions) {
  Json joints = Json::object();
  for (trajectory::Joint j : trajectory::kJoints)
    joints[std::string(1, trajectory::joint_letter(j))] = fourier_series_to_json(functions[j]);
  return Json{{"joints", joints}};
}

void write_functions_file(const std::filesystem::path& path, const trajectory::JointFunctions& functions) {
  // Written with the keys in the documented order (order, constant, cos, sin) for people reading it.
  nlohmann::ordered_json joints = nlohmann::ordered_json::object();
  for (trajectory::Joint j : trajectory::kJoints) {
    const trajectory::FourierSeries& f = functions[j];
    nlohmann::ordered_json entry;
    entry["order"] = f.order();
    entry["constant"] = f.constant();
    entry["cos"] = f.a();
    entry["sin"] = f.b();
    joints[std::string(1, trajectory::joint_letter(j))] = entry;
  }
  nlohmann::ordered_json document;
  document["joints"] = joints;
  write_file_atomically(path, [&](std::ostream& out) { out << document.dump(2) << '\n'; });
}

trajectory::JointFunctions parse_functions(const Json& json, const std::string& origin) {
  require_known_fields(json, {"joints"}, origin);
  const Json& joints = require_field(json, "joints", origin);
  require_known_fields(joints, {"A", "B", "C", "D"}, origin + ": joints");
  trajectory::JointFunctions out;
  for (trajectory::Joint j : trajectory::kJoints) {
    const std::string name(1, trajectory::joint_letter(j));
    const std::string where = origin + ": joints." + name;
    out[j] = parse_fourier_series(require_field(joints, name, origin + ": joints"), where);
  }
  return out;
}

trajectory::JointFunctions read_functions_file(const std::filesystem::path& path) {
  return parse_functions(load_json_file(path), path.string());
}

}  // namespace sixbar::io
