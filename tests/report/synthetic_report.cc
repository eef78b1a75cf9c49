#include "synthetic_report.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include <nlohmann/json.hpp>

#include "io/motion_file.h"
#include "kinematics/trr_chain.h"
#include "mechanism/crank_turn.h"
#include "mechanism/function_analysis.h"
#include "mechanism/linkage.h"
#include "support/planting.h"
#include "mechanism/position_analysis.h"
#include "trajectory/joint_function_fit.h"

namespace sixbar::report::test {
namespace {

using trajectory::Joint;
constexpr double kTwoPi = 2 * std::numbers::pi;

Point3 point3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Point2 point2(mechanism::Complex z) { return {z.real(), z.imag()}; }

nlohmann::json paper_tables() {
  std::ifstream in(std::string(SIXBAR_SOURCE_DIR) + "/data/magpie/paper-tables.json");
  return nlohmann::json::parse(in);
}

trajectory::FourierSeries series_from_json(const nlohmann::json& j) {
  return {j["constant"].get<double>(), j["cos"].get<std::vector<double>>(), j["sin"].get<std::vector<double>>()};
}

kinematics::TrrAngles angles_at(const trajectory::JointFunctions& f, double phi) {
  return {f.psi_A.value(phi), f.psi_B.value(phi), f.psi_C.value(phi), f.psi_D.value(phi)};
}

void add_tables(ReportInput& r, const trajectory::JointFunctionFit& fit) {
  const nlohmann::json paper = paper_tables();
  CoefficientTable t2;
  CountsTable t4;
  const nlohmann::json& printed = paper["table4"];
  for (Joint j : trajectory::kJoints) {
    const auto i = static_cast<std::size_t>(j);
    t2.fitted[i] = fit.functions[j];
    t2.paper[i] = series_from_json(paper["table2"][std::string(1, trajectory::joint_letter(j))]);
    JointCounts c;
    c.linkage_solutions = printed["linkage_solutions"][i].get<long>();
    c.design_candidates = printed["design_candidates"][i].get<long>();
    for (std::size_t p = 0; p < 6; ++p)
      c.reaching_points[p] = printed["mechanisms_reaching_" + std::to_string(11 - p) + "_points"][i].get<long>();
    c.synthesis_seconds = printed["synthesis_hours"][i].get<double>() * 3600;
    c.analysis_seconds = printed["analysis_hours"][i].get<double>() * 3600;
    t4.paper[i] = c;
    if (j != Joint::D) t4.sixbar[i] = JointCounts{1, 1, {0, 0, 0, 0, 0, 1}, 1, 52.5, 3.25};  // D left unknown
  }
  r.table2 = t2;
  r.table4 = t4;
}

// A planted linkage as the generator of joint j, placed at scale `scale` (the motion's units).
struct PlantedGenerator {
  mechanism::Linkage linkage;
  mechanism::FunctionAnalysis analysis;
};

Generator generator_of(Joint j, const PlantedGenerator& p, const trajectory::JointFunctions& f, double scale) {
  Generator g;
  g.joint = j;
  const mechanism::Linkage& l = p.linkage;
  g.linkage = {point2(l.C), point2(l.D), point2(l.F), point2(l.G), point2(l.H)};
  g.psi_start = f[j].value(0);
  g.k = p.analysis.task_points_reached;
  g.transmission_min = p.analysis.transmission.min;
  g.transmission_max = p.analysis.transmission.max;
  const mechanism::LinkLengths lengths = mechanism::link_lengths(l);
  const char* names[] = {"AB (ground)", "AC (crank)", "BD", "BF", "DF", "CG", "CH", "GH", "DG", "FH"};
  for (std::size_t i = 0; i < 10; ++i) g.link_lengths.push_back({names[i], scale * lengths.all()[i]});
  const mechanism::Placement placement{0, scale};
  const mechanism::PlacedLinkage placed = mechanism::place(l, placement);
  g.joints = {{"A", point2(placed.A)}, {"B", point2(placed.B)}, {"C", point2(placed.C)}, {"D", point2(placed.D)},
              {"F", point2(placed.F)}, {"G", point2(placed.G)}, {"H", point2(placed.H)}};
  g.drawing = io::LinkageSketch{point2(l.A), point2(l.B), point2(l.C), point2(l.D), point2(l.F), point2(l.G),
                                point2(l.H), std::string("generator of psi_") + trajectory::joint_letter(j)};
  return g;
}

GeneratorAnimation turn_generator(Joint j, const PlantedGenerator& p, const std::vector<double>& phi) {
  GeneratorAnimation a{j, {}};
  const auto psi_of = mechanism::output_function(p.linkage, p.analysis);
  for (double angle : phi) {
    const mechanism::Configuration c = mechanism::configuration_at(p.linkage, angle, std::polar(1.0, psi_of(angle)));
    const mechanism::Linkage m = mechanism::moved(p.linkage, std::polar(1.0, angle), c.R, c.S);
    a.frames.push_back({{point2(mechanism::Linkage::A), point2(mechanism::Linkage::B), point2(m.C), point2(m.D),
                         point2(m.F), point2(m.G), point2(m.H)}});
  }
  return a;
}

void add_figures(ReportInput& r, const trajectory::Motion& motion, const trajectory::JointFunctionFit& fit) {
  SpatialFigure fig3;
  Path3 discrete{"P_k", {}, "black", true, false, 1.2}, regenerated{"from f_A, f_B, f_C", {}, "#1f5fd0", false, true};
  for (const auto& p : fit.samples.points) discrete.points.push_back(point3(p));
  for (const auto& p : trajectory::regenerate_wrist_path(motion.chain, fit.functions, 360))
    regenerated.points.push_back(point3(p));
  fig3.paths = {discrete, regenerated};
  r.wrist_path = fig3;

  for (Joint j : trajectory::kJoints) {
    JointFunctionPlot plot{j, "samples", {}, {}, {}};
    const std::vector<double>* psi = j == Joint::A ? &fit.samples.psi_A : j == Joint::B ? &fit.samples.psi_B
                                   : j == Joint::C ? &fit.samples.psi_C : nullptr;
    const std::vector<double>& phi = psi ? fit.samples.phi : motion.wrist_angle.phi;
    if (!psi) psi = &motion.wrist_angle.psi_D, plot.samples_label = "Table 3";
    for (std::size_t k = 0; k < phi.size(); ++k) plot.samples.push_back({phi[k], (*psi)[k]});
    for (int i = 0; i <= 360; ++i) {
      const double angle = kTwoPi * i / 360;
      plot.fit.push_back({angle, fit.functions[j].value(angle)});
      if (j != Joint::D) plot.generated.push_back({angle, fit.functions[j].value(angle) + 0.01 * std::sin(3 * angle)});
    }
    r.joint_functions.push_back(plot);
  }

  SpatialFigure fig9;
  Path3 target{"V_i (Table 1)", {}, "#888", true, false, 4}, machine{"rigid chain", {}, "black", false, true};
  for (const auto& v : motion.wingtip) target.points.push_back(point3(v));
  for (int i = 0; i < 360; ++i)
    machine.points.push_back(
        point3(kinematics::wingtip_position(motion.chain, angles_at(fit.functions, kTwoPi * i / 360))));
  fig9.paths = {target, machine};
  r.wingtip_path = fig9;
}

void add_errors(ReportInput& r, const trajectory::Motion& motion, const trajectory::JointFunctionFit& fit) {
  ErrorTable e;
  for (Joint j : trajectory::kJoints) e.joints.push_back({j, 0.01, 0.01 / std::sqrt(2.0)});  // the 0.01 sin 3 phi above
  double worst = 0, squares = 0;
  for (std::size_t i = 0; i < motion.wrist.size(); ++i) {
    const double phi = fit.samples.phi[fit.samples.vertex_index[i]];
    const Eigen::Vector3d wrist = kinematics::wrist_position(motion.chain, angles_at(fit.functions, phi).tr());
    const double d = (wrist - motion.wrist[i]).norm();
    e.wrist_distances.push_back(d);
    worst = std::max(worst, d);
    squares += d * d;
  }
  e.wrist_max = worst;
  e.wrist_rms = std::sqrt(squares / static_cast<double>(motion.wrist.size()));
  for (const auto& w : trajectory::rigid_wingtip_errors(motion, fit)) e.wingtip_distances.push_back(w.fitted);
  r.errors = e;
}

}  // namespace

ReportInput synthetic_report() {
  const trajectory::Motion motion = io::read_motion_file(std::string(SIXBAR_SOURCE_DIR) + "/data/magpie/motion.json");
  const trajectory::JointFunctionFit fit = trajectory::fit_joint_functions(motion);
  ReportInput r;
  r.title = "sixbar design report (synthetic test data)";
  r.notes = {"motion: data/magpie/motion.json", "generators: planted linkages, not the magpie's"};
  add_tables(r, fit);
  add_figures(r, motion, fit);
  add_errors(r, motion, fit);

  Animation a;
  for (int i = 0; i < kAnimationFrames; ++i) a.crank_angle.push_back(kTwoPi * i / kAnimationFrames);
  for (double theta : a.crank_angle) {
    const kinematics::TrrAngles q = angles_at(fit.functions, theta);
    a.chain.push_back({{0, 0, 0}, point3(kinematics::elbow_position(motion.chain, q.tr())),
                       point3(kinematics::wrist_position(motion.chain, q.tr())),
                       point3(kinematics::wingtip_position(motion.chain, q))});
  }
  std::mt19937_64 rng(20261222);
  for (Joint j : trajectory::kJoints) {
    const auto planted = mechanism::plant_task(rng);
    if (!planted) continue;
    PlantedGenerator p{planted->linkage, mechanism::analyze_function_generator(planted->linkage, &planted->tasks)};
    r.generators.push_back(generator_of(j, p, fit.functions, 1.5));
    a.generators.push_back(turn_generator(j, p, a.crank_angle));
  }
  r.animation = a;
  return r;
}

}  // namespace sixbar::report::test
