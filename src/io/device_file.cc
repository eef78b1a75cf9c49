#include "io/device_file.h"

#include <cmath>
#include <numbers>

#include "io/functions_file.h"
#include "io/generator_file.h"
#include "io/linkage_file.h"
#include "io/motion_file.h"

namespace sixbar::io {

namespace {

using device::GeneratorUnit;
using trajectory::Joint;

mechanism::Complex point(const std::complex<double>& z) { return {z.real(), z.imag()}; }

// A generator in the wrong slot parses; device::validate names it.
GeneratorUnit parse_unit(const Json& json, const std::string& where) {
  refuse_unknown_keys(json, {"joint", "linkage", "phi_start", "psi_start", "assembly", "scale", "placement",
                             "transmission", "target"},
                      where);
  GeneratorUnit u;
  const std::string joint = require_string(json, "joint", where);
  if (joint.size() != 1 || joint[0] < 'A' || joint[0] > 'D')
    throw InputError(where + ".joint: expected \"A\", \"B\", \"C\" or \"D\", found \"" + joint + "\"");
  u.joint = static_cast<Joint>(joint[0] - 'A');
  const Json& linkage = require_field(json, "linkage", where);
  refuse_unknown_keys(linkage, {"C", "D", "F", "G", "H"}, where + ".linkage");
  const LinkageJoints l = parse_linkage(linkage, where + ".linkage");
  u.linkage = {point(l.C), point(l.D), point(l.F), point(l.G), point(l.H)};
  u.phi_start = require_number(json, "phi_start", where);
  u.psi_start = require_number(json, "psi_start", where);
  const Json& assembly = require_field(json, "assembly", where);
  refuse_unknown_keys(assembly, {"phi", "psi"}, where + ".assembly");
  u.assembly = {require_number(assembly, "phi", where + ".assembly"), require_number(assembly, "psi", where + ".assembly")};
  u.scale = require_number(json, "scale", where);
  const Json& placement = require_field(json, "placement", where);
  refuse_unknown_keys(placement, {"angle", "layer"}, where + ".placement");
  u.placement = {require_number(placement, "angle", where + ".placement"),
                 require_integer(placement, "layer", where + ".placement")};
  const Json& t = require_field(json, "transmission", where);
  const std::string tw = where + ".transmission";
  refuse_unknown_keys(t, {"kind", "ratio", "sign"}, tw);
  const std::string kind = require_string(t, "kind", tw);
  const auto k = device::transmission_from_name(kind);
  if (!k) throw InputError(tw + ".kind: unknown transmission \"" + kind + "\" (expected direct, bevel or pulley)");
  u.transmission = {*k, require_number(t, "ratio", tw), require_integer(t, "sign", tw)};
  u.target = parse_fourier_series(require_field(json, "target", where), where + ".target");
  return u;
}

}  // namespace

void check_targets(const device::Device& device, const trajectory::JointFunctions& functions, const std::string& origin) {
  for (Joint j : trajectory::kJoints) {
    const double d = function_distance(device[j].target, functions[j]);
    if (!(d <= kTargetTolerance))
      throw InputError(origin + ": generators." + trajectory::joint_letter(j) + ".target: differs from the motion's f_" +
                       trajectory::joint_letter(j) + " by up to " + std::to_string(d) +
                       " rad: the generator was chosen for another motion");
  }
}

double function_distance(const trajectory::FourierSeries& f, const trajectory::FourierSeries& g) {
  double worst = 0;
  for (int k = 0; k < 256; ++k) {
    const double theta = 2 * std::numbers::pi * k / 256;
    worst = std::max(worst, std::abs(f.value(theta) - g.value(theta)));
  }
  return worst;
}

DeviceFile parse_device(const Json& json, const std::string& origin) {
  refuse_unknown_keys(json, {"format", "description", "motion", "crank", "packaging", "generators"}, origin);
  const std::string format = require_string(json, "format", origin);
  if (format != kDeviceFormat)
    throw InputError(origin + ": format: expected \"" + kDeviceFormat + "\", found \"" + format + "\"");
  DeviceFile file;
  file.device.motion = parse_motion(require_field(json, "motion", origin), origin + ": motion");
  const Json& crank = require_field(json, "crank", origin);
  refuse_unknown_keys(crank, {"layer_pitch"}, origin + ": crank");
  file.device.crank.layer_pitch = require_number(crank, "layer_pitch", origin + ": crank");
  const Json& packaging = require_field(json, "packaging", origin);
  refuse_unknown_keys(packaging, {"envelope", "min_transmission"}, origin + ": packaging");
  file.packaging = {require_number(packaging, "envelope", origin + ": packaging"),
                    require_number(packaging, "min_transmission", origin + ": packaging")};
  const Json& generators = require_field(json, "generators", origin);
  refuse_unknown_keys(generators, {"A", "B", "C", "D"}, origin + ": generators");
  for (Joint j : trajectory::kJoints) {
    const std::string name(1, trajectory::joint_letter(j));
    file.device[j] = parse_unit(require_field(generators, name, origin + ": generators"), origin + ": generators." + name);
  }
  if (const auto issue = device::validate(file.device)) throw InputError(origin + ": " + issue->item + ": " + issue->what);
  return file;
}

DeviceFile read_device_file(const std::filesystem::path& path) {
  return parse_device(load_json_file(path), path.string());
}

Json device_to_json(const device::Device& d, const PackagingRecord& packaging) {
  Json generators = Json::object();
  for (Joint j : trajectory::kJoints) {
    const GeneratorUnit& u = d[j];
    const LinkageJoints l{u.linkage.C, u.linkage.D, u.linkage.F, u.linkage.G, u.linkage.H};
    generators[std::string(1, trajectory::joint_letter(j))] = Json{
        {"joint", std::string(1, trajectory::joint_letter(u.joint))},
        {"linkage", linkage_to_json(l)},
        {"phi_start", u.phi_start},
        {"psi_start", u.psi_start},
        {"assembly", {{"phi", u.assembly.phi}, {"psi", u.assembly.psi}}},
        {"scale", u.scale},
        {"placement", {{"angle", u.placement.angle}, {"layer", u.placement.layer}}},
        {"transmission", {{"kind", device::transmission_name(u.transmission.kind)},
                          {"ratio", u.transmission.ratio},
                          {"sign", u.transmission.sign}}},
        {"target", fourier_series_to_json(u.target)}};
  }
  return Json{{"format", kDeviceFormat},
              {"motion", motion_to_json(d.motion)},
              {"crank", {{"layer_pitch", d.crank.layer_pitch}}},
              {"packaging", {{"envelope", packaging.envelope}, {"min_transmission", packaging.min_transmission}}},
              {"generators", generators}};
}

void write_device_file(const std::filesystem::path& path, const device::Device& device,
                       const PackagingRecord& packaging) {
  save_json_file(path, device_to_json(device, packaging));
}

}  // namespace sixbar::io
