#include "io/motion_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <initializer_list>
#include <numbers>
#include <set>

#include "trajectory/closed_polygon.h"

namespace sixbar::io {
namespace {

using trajectory::Motion;

std::string num(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

// Appending (rather than "(" + std::string) sidesteps a GCC 12 -Wrestrict false positive.
std::string bracketed(const char* open, std::initializer_list<double> values, const char* close) {
  std::string s = open;
  const char* separator = "";
  for (double v : values) {
    s += separator;
    s += num(v);
    separator = ", ";
  }
  s += close;
  return s;
}

// Coordinates within rounding of zero (a point computed on an axis) print as 0.
double display(double v) { return std::abs(v) < 1e-12 ? 0.0 : v; }

std::string point_text(const Eigen::Vector3d& p) {
  return bracketed("(", {display(p.x()), display(p.y()), display(p.z())}, ")");
}

std::string item(const std::string& array, std::size_t i) { return array + "[" + std::to_string(i) + "]"; }

std::string reach_text(const kinematics::TrrChain& chain) {
  return bracketed("[", {chain.min_reach(), chain.max_reach()}, "]");
}

double positive_length(const Json& chain, const std::string& name, const std::string& where) {
  const double value = require_number(chain, name, where);
  if (!(value > 0)) throw InputError(field_path(where, name) + ": must be positive, found " + num(value));
  return value;
}

std::vector<Eigen::Vector3d> read_points(const Json& json, const std::string& where) {
  if (!json.is_array()) throw InputError(where + ": expected an array of [x, y, z] points");
  std::vector<Eigen::Vector3d> points;
  points.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    std::vector<double> p = as_number_array(json[i], item(where, i), 3);
    points.emplace_back(p[0], p[1], p[2]);
  }
  return points;
}

std::string top_level_string(const Json& json, const char* name, const std::string& origin) {
  const Json& value = json[name];
  if (!value.is_string())
    throw InputError(origin + ": " + name + ": expected a string, found " +
                     (value.is_null() ? std::string("null") : std::string(value.type_name())));
  return value.get<std::string>();
}

int read_order(const Json& orders, const char* joint, int fallback, const std::string& where) {
  if (!has_field(orders, joint)) return fallback;
  const int order = require_integer(orders, joint, where);
  if (order < 0 || order > 100)
    throw InputError(field_path(where, joint) + ": must be between 0 and 100, found " + std::to_string(order));
  return order;
}

void check_wrist_points(const Motion& m, const std::string& origin) {
  const std::size_t N = m.wrist.size();
  if (N < 3)
    throw InputError(origin + ": wrist: a closed path needs at least 3 points, found " + std::to_string(N));
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t next = (i + 1) % N;
    if (m.wrist[next] == m.wrist[i])
      throw InputError(origin + ": " + item("wrist", next) + ": repeats " + item("wrist", i) + " " +
                       point_text(m.wrist[i]) + "; consecutive points must differ (a zero-length segment" +
                       (next == 0 ? ", the path closes by itself: do not repeat the first point at the end)"
                                  : ")"));
  }
}

void check_wrist_angle(const Motion& m, const std::string& where) {
  const auto& phi = m.wrist_angle.phi;
  const std::size_t n = phi.size();
  if (m.wrist_angle.psi_D.size() != n)
    throw InputError(where + ": phi has " + std::to_string(n) + " entries but psi_D has " +
                     std::to_string(m.wrist_angle.psi_D.size()));
  const std::size_t needed = 2 * static_cast<std::size_t>(m.orders.D) + 1;
  if (n < needed || n < 2)
    throw InputError(where + ": " + std::to_string(n) + " samples cannot determine a Fourier series of order " +
                     std::to_string(m.orders.D) + " (orders.D); at least " + std::to_string(std::max<std::size_t>(needed, 2)) +
                     " are needed");
  // The psi_D fit is the discrete Fourier transform of equally spaced samples (docs/equations.md §1).
  constexpr double kTolerance = 1e-5;  // Table 3 prints phi to 6 decimals
  for (std::size_t k = 0; k < n; ++k) {
    const double expected = 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    if (std::abs(phi[k] - expected) > kTolerance)
      throw InputError(where + ".phi[" + std::to_string(k) + "]: expected " + num(expected) + " = 2 pi " +
                       std::to_string(k) + "/" + std::to_string(n) + ", found " + num(phi[k]) +
                       " (phi must be equally spaced on [0, 2 pi), starting at 0)");
  }
}

}  // namespace

Motion parse_motion(const Json& json, const std::string& origin) {
  if (!json.is_object()) throw InputError(origin + ": expected a JSON object at the top level");
  static const std::set<std::string> known = {"description", "chain",  "wrist",  "wingtip", "spacing",
                                              "branch",      "orders", "wrist_angle", "convention"};
  for (const auto& [key, value] : json.items())
    if (!known.contains(key)) throw InputError(origin + ": unknown field '" + key + "'");

  Motion m;
  const std::string chain_where = origin + ": chain";
  const Json& chain = require_field(json, "chain", origin);
  require_known_fields(chain, {"type", "l1", "l2", "l3"}, chain_where);
  const std::string type = require_string(chain, "type", chain_where);
  if (type != "TRR") throw InputError(chain_where + ".type: only \"TRR\" is supported, found \"" + type + "\"");
  m.chain.l1 = positive_length(chain, "l1", chain_where);
  m.chain.l2 = positive_length(chain, "l2", chain_where);
  m.chain.l3 = positive_length(chain, "l3", chain_where);

  m.wrist = read_points(require_field(json, "wrist", origin), origin + ": wrist");
  if (has_field(json, "wingtip")) {
    m.wingtip = read_points(json["wingtip"], origin + ": wingtip");
    if (m.wingtip.size() != m.wrist.size())
      throw InputError(origin + ": wingtip: expected one point per wrist point (" + std::to_string(m.wrist.size()) +
                       "), found " + std::to_string(m.wingtip.size()));
  }
  if (has_field(json, "spacing")) {
    m.spacing = as_finite_number(json["spacing"], origin + ": spacing");
    if (!(m.spacing > 0)) throw InputError(origin + ": spacing: must be positive, found " + num(m.spacing));
  }
  if (has_field(json, "branch")) {
    const std::string branch = top_level_string(json, "branch", origin);
    if (branch == "minus") m.branch = kinematics::IkBranch::kMinus;
    else if (branch == "plus") m.branch = kinematics::IkBranch::kPlus;
    else throw InputError(origin + ": branch: expected \"minus\" or \"plus\", found \"" + branch + "\"");
  }
  if (has_field(json, "convention")) {
    const std::string convention = top_level_string(json, "convention", origin);
    if (convention == "literal") m.convention = trajectory::FourierConvention::kLiteral;
    else if (convention == "periodic") m.convention = trajectory::FourierConvention::kPeriodic;
    else throw InputError(origin + ": convention: expected \"literal\" or \"periodic\", found \"" + convention + "\"");
  }
  if (has_field(json, "orders")) {
    const Json& orders = json["orders"];
    const std::string where = origin + ": orders";
    if (!orders.is_object()) throw InputError(where + ": expected an object {\"A\": 4, \"B\": 4, \"C\": 2, \"D\": 6}");
    require_known_fields(orders, {"A", "B", "C", "D"}, where);
    m.orders.A = read_order(orders, "A", m.orders.A, where);
    m.orders.B = read_order(orders, "B", m.orders.B, where);
    m.orders.C = read_order(orders, "C", m.orders.C, where);
    m.orders.D = read_order(orders, "D", m.orders.D, where);
  }
  const std::string angle_where = origin + ": wrist_angle";
  const Json& wrist_angle = require_field(json, "wrist_angle", origin);
  require_known_fields(wrist_angle, {"phi", "psi_D"}, angle_where);
  m.wrist_angle.phi = as_number_array(require_field(wrist_angle, "phi", angle_where), angle_where + ".phi");
  m.wrist_angle.psi_D = as_number_array(require_field(wrist_angle, "psi_D", angle_where), angle_where + ".psi_D");
  for (std::size_t k = 0; k < m.wrist_angle.psi_D.size(); ++k)
    if (!(std::abs(m.wrist_angle.psi_D[k]) <= 1e6))
      throw InputError(angle_where + ".psi_D[" + std::to_string(k) + "]: " + num(m.wrist_angle.psi_D[k]) +
                       " rad is not a joint angle (at most 1e6 in magnitude)");

  check_wrist_points(m, origin);
  check_wrist_angle(m, angle_where);
  std::size_t n = 0;
  for (std::size_t i = 0; i < m.wrist.size(); ++i) {
    const double length = (m.wrist[(i + 1) % m.wrist.size()] - m.wrist[i]).norm();
    n += static_cast<std::size_t>(std::min(length / m.spacing, 1e12)) + 1;
  }
  if (n > trajectory::kMaxPolygonPoints)
    throw InputError(origin + ": spacing: " + num(m.spacing) + " would discretize the wrist path into about " +
                     std::to_string(n) + " points, more than " + std::to_string(trajectory::kMaxPolygonPoints));
  return m;
}

Motion read_motion_file(const std::filesystem::path& path) {
  return parse_motion(load_json_file(path), path.string());
}

Json motion_to_json(const Motion& m) {
  auto points = [](const std::vector<Eigen::Vector3d>& ps) {
    Json a = Json::array();
    for (const auto& p : ps) a.push_back({p.x(), p.y(), p.z()});
    return a;
  };
  Json j;
  j["chain"] = {{"type", "TRR"}, {"l1", m.chain.l1}, {"l2", m.chain.l2}, {"l3", m.chain.l3}};
  j["wrist"] = points(m.wrist);
  if (!m.wingtip.empty()) j["wingtip"] = points(m.wingtip);
  j["spacing"] = m.spacing;
  j["branch"] = m.branch == kinematics::IkBranch::kMinus ? "minus" : "plus";
  j["convention"] = m.convention == trajectory::FourierConvention::kLiteral ? "literal" : "periodic";
  j["orders"] = {{"A", m.orders.A}, {"B", m.orders.B}, {"C", m.orders.C}, {"D", m.orders.D}};
  j["wrist_angle"] = {{"phi", m.wrist_angle.phi}, {"psi_D", m.wrist_angle.psi_D}};
  return j;
}

void write_motion_file(const std::filesystem::path& path, const Motion& motion) {
  save_json_file(path, motion_to_json(motion));
}

void throw_if_failed(const trajectory::JointFunctionFit& fit, const Motion& m, const std::string& origin) {
  using trajectory::StageStatus;
  switch (fit.status) {
    case StageStatus::kSuccess:
      // A backstop for overflow (psi_D = 1e300 gave an RMS of inf): every fitted number must be finite.
      for (trajectory::Joint j : trajectory::kJoints) {
        const trajectory::FourierSeries& f = fit.functions[j];
        bool finite = std::isfinite(fit.rms_residual[static_cast<std::size_t>(j)]) && std::isfinite(f.constant());
        for (double c : f.a()) finite = finite && std::isfinite(c);
        for (double c : f.b()) finite = finite && std::isfinite(c);
        if (!finite)
          throw InputError(origin + ": " + (j == trajectory::Joint::D ? "wrist_angle.psi_D" : "wrist") +
                           ": the fit of psi_" + trajectory::joint_letter(j) +
                           " overflows a double: the values are too large");
      }
      return;
    case StageStatus::kPolygonFailed:
      switch (fit.polygon_status) {
        case trajectory::PolygonStatus::kTooFewPoints:
          throw InputError(origin + ": wrist: a closed path needs at least 3 points");
        case trajectory::PolygonStatus::kNonPositiveSpacing:
          throw InputError(origin + ": spacing: must be positive, found " + num(m.spacing));
        case trajectory::PolygonStatus::kDuplicatePoint:
          throw InputError(origin + ": " + item("wrist", (fit.bad_vertex + 1) % m.wrist.size()) + ": repeats " +
                           item("wrist", fit.bad_vertex) + "; consecutive points must differ");
        case trajectory::PolygonStatus::kTooManyPoints:
          throw InputError(origin + ": spacing: " + num(m.spacing) + " gives more than " +
                           std::to_string(trajectory::kMaxPolygonPoints) + " points");
        case trajectory::PolygonStatus::kSuccess:
          break;
      }
      break;
    case StageStatus::kWristPointFailed: {
      const std::size_t i = fit.bad_vertex;
      const std::string where = origin + ": " + item("wrist", i) + ": point " + point_text(m.wrist[i]);
      if (fit.ik_status == kinematics::IkStatus::kOnYAxis)
        throw InputError(where + " lies on the y-axis (x = z = 0), where psi_A is undefined (paper eq. 12)");
      throw InputError(where + " is out of reach: its distance from the shoulder is " + num(fit.bad_distance) +
                       ", the chain reaches [|l1 - l2|, l1 + l2] = " + reach_text(m.chain));
    }
    case StageStatus::kInverseKinematicsFailed: {
      const std::size_t i = fit.bad_edge, next = (i + 1) % m.wrist.size();
      const std::string where = origin + ": wrist: the segment from " + item("wrist", i) + " to " +
                                item("wrist", next) + " passes through " +
                                point_text(fit.samples.points[fit.bad_point]) + " (P_" +
                                std::to_string(fit.bad_point + 1) + ")";
      if (fit.ik_status == kinematics::IkStatus::kOnYAxis)
        throw InputError(where + ", on the y-axis, where psi_A is undefined (paper eq. 12)");
      throw InputError(where + ", out of reach: its distance from the shoulder is " + num(fit.bad_distance) +
                       ", the chain reaches " + reach_text(m.chain));
    }
    case StageStatus::kDiscontinuous: {
      const std::string joint(1, trajectory::joint_letter(fit.bad_joint));
      const std::size_t i = fit.bad_edge, next = (i + 1) % m.wrist.size();
      const std::string where = fit.bad_point == 0
                                    ? std::string("closing the period at wrist[0]")
                                    : "near " + point_text(fit.samples.points[fit.bad_point]) + " (P_" +
                                          std::to_string(fit.bad_point + 1) + ", on the segment from " +
                                          item("wrist", i) + " to " + item("wrist", next) + ")";
      const std::string cause =
          fit.bad_point == 0 ? "the path winds around the y-axis, so psi_" + joint + " is not periodic"
                             : "the path passes too close to the y-axis (or the spacing is too coarse for "
                               "the motion), so psi_" + joint + " would not be continuous";
      throw InputError(origin + ": wrist: psi_" + joint + " jumps by " + num(fit.bad_step) + " rad " + where +
                       " (more than pi/4 between consecutive points): " + cause);
    }
    case StageStatus::kFitFailed: {
      const std::string joint(1, trajectory::joint_letter(fit.bad_joint));
      throw InputError(origin + ": orders." + joint + ": the Fourier fit of psi_" + joint +
                       " failed (too few samples for that order, or a non-finite sample)");
    }
  }
  throw InputError(origin + ": the joint trajectory could not be computed");
}

}  // namespace sixbar::io
