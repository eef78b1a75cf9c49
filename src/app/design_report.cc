#include "app/design_report.h"

#include <cstdio>
#include <numbers>

#include "app/command.h"
#include "device/dimension_table.h"
#include "io/input_error.h"
#include "io/json_file.h"
#include "io/functions_file.h"
#include "kinematics/trr_chain.h"
#include "report/report.h"

namespace sixbar::app {

namespace {

namespace fs = std::filesystem;
using trajectory::Joint;

report::Point3 point3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
report::Point2 point2(mechanism::Complex z) { return {z.real(), z.imag()}; }

candidates::Table4 read_table4(const fs::path& path) {
  const io::Json j = io::load_json_file(path);
  const std::string where = path.string();
  candidates::Table4 t;
  t.linkage_solutions = static_cast<std::size_t>(io::require_integer(j, "linkage_solutions", where));
  t.design_candidates = static_cast<std::size_t>(io::require_integer(j, "design_candidates", where));
  const io::Json& points = io::require_field(j, "points", where);
  for (int k = 11; k >= 6; --k)
    t.k_points(k) = static_cast<std::size_t>(io::require_integer(points, std::to_string(k), where + ": points"));
  t.fully_rotating = static_cast<std::size_t>(io::require_integer(j, "fully_rotating", where));
  t.synthesis_seconds = io::require_number(j, "synthesis_seconds", where);
  t.analysis_seconds = io::require_number(j, "analysis_seconds", where);
  return t;
}

report::JointCounts counts(const candidates::Table4& t) {
  report::JointCounts c;
  c.linkage_solutions = static_cast<long>(t.linkage_solutions);
  c.design_candidates = static_cast<long>(t.design_candidates);
  for (int k = 11; k >= 6; --k) c.reaching_points[static_cast<std::size_t>(11 - k)] = static_cast<long>(t.k_points(k));
  c.fully_rotating = static_cast<long>(t.fully_rotating);
  c.synthesis_seconds = t.synthesis_seconds;
  c.analysis_seconds = t.analysis_seconds;
  return c;
}

// The paper's Table 2 and Table 4 (data/magpie/paper-tables.json), beside sixbar's for the built-in magpie.
void add_paper_tables(report::ReportInput& in) {
  const fs::path path = data_path("magpie/paper-tables.json");
  const io::Json j = io::load_json_file(path);
  const io::Json& t4 = io::require_field(j, "table4", path.string());
  const char* rows[] = {"mechanisms_reaching_11_points", "mechanisms_reaching_10_points", "mechanisms_reaching_9_points",
                        "mechanisms_reaching_8_points", "mechanisms_reaching_7_points", "mechanisms_reaching_6_points"};
  for (Joint joint : trajectory::kJoints) {
    const auto i = static_cast<std::size_t>(joint);
    const std::string letter(1, trajectory::joint_letter(joint));
    in.table2->paper[i] = io::parse_fourier_series(j.at("table2").at(letter), path.string() + ": table2." + letter);
    report::JointCounts c;
    c.linkage_solutions = t4.at("linkage_solutions").at(i).get<long>();
    c.design_candidates = t4.at("design_candidates").at(i).get<long>();
    for (std::size_t r = 0; r < 6; ++r) c.reaching_points[r] = t4.at(rows[r]).at(i).get<long>();
    c.synthesis_seconds = 3600 * t4.at("synthesis_hours").at(i).get<double>();
    c.analysis_seconds = 3600 * t4.at("analysis_hours").at(i).get<double>();
    in.table4->paper[i] = c;
  }
}

report::Generator generator_entry(const DesignRecord& r, Joint joint) {
  const io::GeneratorFile& g = r.joints[static_cast<std::size_t>(joint)].generator;
  report::Generator out;
  out.joint = joint;
  const io::LinkageJoints& l = g.built_linkage();
  out.linkage = {point2(l.C), point2(l.D), point2(l.F), point2(l.G), point2(l.H)};
  out.phi_start = g.built_phi_start();
  out.psi_start = g.built_psi_start();
  out.k = g.k;
  out.structural_error = g.built_structural_error();
  out.transmission_min = g.refined ? g.refined->transmission_min : g.transmission_min;
  out.transmission_max = g.refined ? g.refined->transmission_max : g.transmission_max;
  if (g.refined) {
    out.synthesized_structural_error = g.structural_error;
    out.refined_meets = static_cast<int>(g.refined->meet_phi.size());
  }
  out.drawing = io::LinkageSketch{{0, 0}, {1, 0}, point2(l.C), point2(l.D), point2(l.F), point2(l.G), point2(l.H),
                                  std::string("f_") + trajectory::joint_letter(joint)};
  if (r.packaging && r.packaging->ok()) {
    const auto table = device::dimension_table(r.packaging->device, r.packaging->checks);
    const auto& d = table.generators[static_cast<std::size_t>(joint)];
    for (const auto& link : d.links) out.link_lengths.push_back({link.name, link.length});
    for (const auto& p : d.pivots) out.joints.push_back({std::string(1, p.name), {p.x, p.y}});
    out.transmission_min = d.transmission_min;
    out.transmission_max = d.transmission_max;
  }
  return out;
}

void add_fit_figures(report::ReportInput& in, const DesignRecord& r) {
  const auto& s = r.fit.samples;
  report::SpatialFigure fig3;
  report::Path3 target{"wrist points W_i", {}, "#777777", true, true, 4};
  for (const auto& w : r.motion.wrist) target.points.push_back(point3(w));
  report::Path3 polygon{"discretized path P_k", {}, "#9a9a9a", false, true};
  for (const auto& p : s.points) polygon.points.push_back(point3(p));
  fig3.paths = {polygon, target};
  if (r.simulation) {
    report::Path3 wrist{"generated wrist", {}, "black", false, true};
    for (const auto& row : r.simulation->rows) wrist.points.push_back(point3(row.wrist));
    fig3.paths.push_back(wrist);
  }
  in.wrist_path = fig3;
  for (Joint joint : trajectory::kJoints) {
    report::JointFunctionPlot plot;
    plot.joint = joint;
    const std::vector<double>* psi = joint == Joint::A ? &s.psi_A : joint == Joint::B ? &s.psi_B : &s.psi_C;
    const std::vector<double>& phi = joint == Joint::D ? r.motion.wrist_angle.phi : s.phi;
    if (joint == Joint::D) psi = &r.motion.wrist_angle.psi_D;
    for (std::size_t k = 0; k < phi.size() && k < psi->size(); ++k) plot.samples.push_back({phi[k], (*psi)[k]});
    for (int k = 0; k <= 360; ++k) {
      const double phi_k = 2 * std::numbers::pi * k / 360;
      plot.fit.push_back({phi_k, r.fit.functions[joint].value(phi_k)});
    }
    if (r.simulation)
      for (const auto& row : r.simulation->rows)
        if (row.theta <= 2 * std::numbers::pi + 1e-12) plot.generated.push_back({row.theta, row.psi[static_cast<std::size_t>(joint)]});
    in.joint_functions.push_back(plot);
  }
}

void add_simulation(report::ReportInput& in, const DesignRecord& r) {
  const device::SimulationResult& sim = *r.simulation;
  report::SpatialFigure fig9;
  report::Path3 target{"wingtip points V_i (target)", {}, "#9a9a9a", true, false, 4};
  for (const auto& v : r.motion.wingtip) target.points.push_back(point3(v));
  report::Path3 tip{"generated wingtip", {}, "black", false, true};
  for (const auto& row : sim.rows) tip.points.push_back(point3(row.tip));
  fig9.paths = {target, tip};
  in.wingtip_path = fig9;
  report::ErrorTable e;
  for (Joint j : trajectory::kJoints)
    e.joints.push_back({j, sim.joint_errors[static_cast<std::size_t>(j)].max, sim.joint_errors[static_cast<std::size_t>(j)].rms});
  e.wrist_max = sim.wrist.max;
  e.wrist_rms = sim.wrist.rms;
  for (const auto& p : sim.wrist_points) e.wrist_distances.push_back(p.distance);
  for (const auto& p : sim.wingtip_points) e.wingtip_distances.push_back(p.distance);
  in.errors = e;
  report::Animation a;
  const std::size_t stride = std::max<std::size_t>(1, sim.rows.size() / 90);
  for (Joint j : trajectory::kJoints) a.generators.push_back({j, {}});
  for (std::size_t k = 0; k < sim.rows.size(); k += stride) {
    const auto& row = sim.rows[k];
    a.crank_angle.push_back(row.theta);
    const kinematics::TrAngles q{row.psi[0], row.psi[1], row.psi[2]};
    a.chain.push_back({{0, 0, 0}, point3(kinematics::elbow_position(r.motion.chain, q)), point3(row.wrist), point3(row.tip)});
    for (Joint j : trajectory::kJoints) {
      const auto i = static_cast<std::size_t>(j);
      const auto p = device::generator_pose(r.packaging->device[j], sim.generators[i][k]);
      a.generators[i].frames.push_back({{point2(p.A), point2(p.B), point2(p.C), point2(p.D), point2(p.F), point2(p.G), point2(p.H)}});
    }
  }
  in.animation = a;
}

}  // namespace

JointDesign read_joint_design(const fs::path& folder, Joint joint) {
  JointDesign d;
  d.generator = io::read_generator_file(folder / "generator.json");
  if (d.generator.joint != joint)
    throw io::InputError((folder / "generator.json").string() + ": joint: expected " + trajectory::joint_letter(joint));
  d.table4 = read_table4(folder / "table4.json");
  return d;
}

void write_design_report(const fs::path& path, const DesignRecord& r) {
  report::ReportInput in;
  in.title = "sixbar design: " + r.motion_path.filename().string();
  // The file's name and fingerprint, not its path: the page names nothing of the machine it was made on.
  in.notes.push_back(r.builtin_magpie ? "motion: the built-in magpie (data/magpie/motion.json, fingerprint " +
                                            r.motion_fingerprint + ")"
                                      : "motion: " + r.motion_path.filename().string() + " (fingerprint " +
                                            r.motion_fingerprint + ")");
  in.table2 = report::CoefficientTable{};
  in.table4 = report::CountsTable{};
  for (Joint j : trajectory::kJoints) {
    const auto i = static_cast<std::size_t>(j);
    in.table2->fitted[i] = r.fit.functions[j];
    in.table4->sixbar[i] = counts(r.joints[i].table4);
    in.generators.push_back(generator_entry(r, j));
  }
  if (r.builtin_magpie) add_paper_tables(in);
  add_fit_figures(in, r);
  if (r.simulation) add_simulation(in, r);
  if (r.packaging && !r.packaging->ok()) in.notes.push_back("packaging failed: " + r.packaging->issue->describe());
  report::write_report(path, in);
}

void print_design_summary(const DesignRecord& r) {
  for (Joint j : trajectory::kJoints) {
    const auto& g = r.joints[static_cast<std::size_t>(j)].generator;
    std::printf("  %c: k = %d, crank %s, structural error %.4g rad, transmission %.1f..%.1f deg\n",
                trajectory::joint_letter(j), g.k, g.crank_fully_rotates ? "turns fully" : "does not turn fully",
                g.structural_error, g.transmission_min * 180 / std::numbers::pi, g.transmission_max * 180 / std::numbers::pi);
    if (g.refined)
      std::printf("     refined (built): structural error %.4g rad, meets f at %zu points, transmission %.1f..%.1f deg\n",
                  g.refined->structural_error, g.refined->meet_phi.size(), g.refined->transmission_min * 180 / std::numbers::pi,
                  g.refined->transmission_max * 180 / std::numbers::pi);
  }
  if (!r.simulation) return;
  const auto& sim = *r.simulation;
  for (Joint j : trajectory::kJoints)
    std::printf("  psi_%c - f_%c over the turn: max %.4g rad, RMS %.4g rad\n", trajectory::joint_letter(j),
                trajectory::joint_letter(j), sim.joint_errors[static_cast<std::size_t>(j)].max,
                sim.joint_errors[static_cast<std::size_t>(j)].rms);
  std::printf("  wrist to the target path: max %.4g, RMS %.4g\n", sim.wrist.max, sim.wrist.rms);
}

}  // namespace sixbar::app
