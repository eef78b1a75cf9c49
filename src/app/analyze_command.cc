// `sixbar analyze LINKAGE.json [--tasks TASKS.json] [--out DIR] [--phi RAD]`: a Stephenson II function
// generator over a full crank turn (branches, turning points, defects, transmission angles) with drawings.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>

#include "app/command.h"
#include "io/input_error.h"
#include "io/json_file.h"
#include "io/linkage_drawing.h"
#include "io/linkage_file.h"
#include "mechanism/function_analysis.h"

namespace sixbar::app {
namespace {

namespace fs = std::filesystem;
using mechanism::Complex;

io::Point2 point(Complex z) { return {z.real(), z.imag()}; }

io::Json branch_json(const mechanism::Branch& b) {
  return io::Json{{"phi", b.phi},         {"psi", b.psi},         {"closed", b.closed},
                  {"turns", b.turns},     {"circuit", b.circuit}, {"start_turning_point", b.start_turning_point},
                  {"end_turning_point", b.end_turning_point}};
}

void run_analyze(const std::string& linkage_option, const std::string& tasks_option, const std::string& out_option,
                 double phi_draw) {
  if (!std::isfinite(phi_draw)) throw io::InputError("--phi: not a finite angle");
  const io::LinkageJoints joints = io::load_linkage_file(linkage_option);
  const mechanism::Linkage linkage{joints.C, joints.D, joints.F, joints.G, joints.H};
  const std::string why = mechanism::degeneracy(linkage);
  if (!why.empty()) throw io::InputError(linkage_option + ": degenerate linkage: " + why);

  mechanism::TaskPositions tasks;
  const bool have_tasks = !tasks_option.empty();
  if (have_tasks) {
    const io::TaskList list = io::load_tasks_file(tasks_option);
    for (int j = 0; j < mechanism::kTaskPositions; ++j) {
      tasks.phi[j] = list.phi[std::size_t(j)];
      tasks.psi[j] = list.psi[std::size_t(j)];
    }
  }
  const mechanism::FunctionAnalysis a =
      mechanism::analyze_function_generator(linkage, have_tasks ? &tasks : nullptr);

  const fs::path out_dir(out_option);
  std::error_code error;
  fs::create_directories(out_dir, error);
  if (error || !fs::is_directory(out_dir))
    throw io::InputError(out_dir.string() + ": cannot create the output folder" +
                         (error ? ": " + error.message() : std::string()));

  io::Json json;
  json["linkage"] = io::linkage_to_json(joints);
  json["crank_fully_rotates"] = a.crank_fully_rotates;
  json["working_branch"] = a.working_branch;
  json["num_circuits"] = a.turn.num_circuits;
  if (have_tasks) {
    json["task_points_reached"] = a.task_points_reached;
    json["defects"] = {{"circuit", a.defects.circuit},
                       {"branch", a.defects.branch},
                       {"order", a.defects.order},
                       {"unreached", a.defects.unreached}};
    json["structural_error"] = a.structural_error_at_tasks;
    io::Json list = io::Json::array();
    for (int j = 0; j < mechanism::kTaskPositions; ++j) {
      const auto& t = a.tasks[std::size_t(j)];
      list.push_back({{"phi", tasks.phi[j]},
                      {"psi", tasks.psi[j]},
                      {"reached", t.reached},
                      {"branch", t.branch},
                      {"circuit", t.circuit},
                      {"psi_error", t.psi_error}});
    }
    json["tasks"] = list;
  } else {
    json["task_points_reached"] = nullptr;
    json["defects"] = nullptr;
  }
  json["transmission_angle"] = {{"min", a.transmission.min},     {"max", a.transmission.max},
                                {"min_G", a.transmission.min_G}, {"max_G", a.transmission.max_G},
                                {"min_H", a.transmission.min_H}, {"max_H", a.transmission.max_H},
                                {"unit", "rad"}};
  json["link_length_ratio"] = a.link_length_ratio;
  json["footprint"] = {{"x_min", a.footprint.x_min}, {"x_max", a.footprint.x_max}, {"y_min", a.footprint.y_min},
                       {"y_max", a.footprint.y_max}, {"width", a.footprint.width()}, {"height", a.footprint.height()}};
  io::Json branches = io::Json::array();
  for (const auto& b : a.turn.branches) branches.push_back(branch_json(b));
  json["branches"] = branches;
  io::Json turning = io::Json::array();
  for (const auto& tp : a.turn.turning_points) turning.push_back({{"phi", tp.phi}, {"psi", tp.psi}});
  json["turning_points"] = turning;
  const fs::path analysis_path = out_dir / "analysis.json";
  io::save_json_file(analysis_path, json);

  // The linkage at phi_draw on the working branch (or its initial configuration when phi_draw is off it).
  mechanism::Linkage shown = linkage;
  double phi_shown = 0;
  if (a.working_branch >= 0) {
    const double psi = mechanism::branch_psi(a.turn, a.working_branch, linkage, phi_draw);
    if (std::isfinite(psi)) {
      const auto c = mechanism::configuration_at(linkage, phi_draw, std::polar(1.0, psi));
      shown = mechanism::moved(linkage, std::polar(1.0, phi_draw), c.R, c.S);
      phi_shown = phi_draw;
    }
  }
  char title[160];
  std::snprintf(title, sizeof title, "Stephenson II function generator at phi = %.1f deg", phi_shown * 180 / std::numbers::pi);
  const io::LinkageSketch sketch{point(mechanism::Linkage::A), point(mechanism::Linkage::B), point(shown.C),
                                 point(shown.D), point(shown.F), point(shown.G), point(shown.H), title};
  const fs::path linkage_figure = out_dir / "linkage.svg";
  io::linkage_svg(sketch).save(linkage_figure);

  io::InputOutputCurves curves;
  curves.title = "Input-output curve: every branch over a crank turn";
  for (const auto& b : a.turn.branches) {
    std::vector<io::Point2> pts;
    for (std::size_t k = 0; k < b.phi.size(); ++k) pts.push_back({b.phi[k], b.psi[k]});
    curves.branches.push_back(pts);
  }
  if (have_tasks)
    for (int j = 0; j < mechanism::kTaskPositions; ++j) curves.task_points.push_back({tasks.phi[j], tasks.psi[j]});
  const fs::path curve_figure = out_dir / "input_output.svg";
  io::input_output_svg(curves).save(curve_figure);

  std::printf("sixbar analyze: %s\n", linkage_option.c_str());
  std::printf("  %zu branches on %d circuits, %zu turning points (sextic solved at %d crank angles)\n",
              a.turn.branches.size(), a.turn.num_circuits, a.turn.turning_points.size(), a.turn.samples);
  std::printf("  crank fully rotates on the working branch: %s\n", a.crank_fully_rotates ? "yes" : "no");
  if (have_tasks) {
    std::printf("  %d-point mechanism; defects: circuit %s, branch %s, order %s, %d unreached\n",
                a.task_points_reached, a.defects.circuit ? "yes" : "no", a.defects.branch ? "yes" : "no",
                a.defects.order ? "yes" : "no", a.defects.unreached);
    std::printf("  structural error at the task points: %.3g rad\n", a.structural_error_at_tasks);
  }
  std::printf("  transmission angle %.1f..%.1f deg, link-length ratio %.2f, footprint %.2f x %.2f |AB|\n",
              a.transmission.min * 180 / std::numbers::pi, a.transmission.max * 180 / std::numbers::pi, a.link_length_ratio,
              a.footprint.width(), a.footprint.height());
  std::printf("  wrote %s\n        %s\n        %s\n", analysis_path.string().c_str(), linkage_figure.string().c_str(),
              curve_figure.string().c_str());
}

const CommandRegistration registration({"analyze", 40, [](CLI::App& app) {
  auto* command = app.add_subcommand(
      "analyze", "Analyse a Stephenson II function generator over a full crank turn (branches, defects, drawings)");
  auto linkage = std::make_shared<std::string>();
  auto tasks = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("out/analyze");
  auto phi = std::make_shared<double>(0.0);
  command->add_option("linkage", *linkage, "LINKAGE.json: {\"C\": [re, im], ..., \"H\": [...]} with A = 0, B = 1")
      ->required();
  command->add_option("--tasks", *tasks, "TASKS.json: {\"phi\": [...], \"psi\": [...]}, 11 entries from (0, 0)");
  command->add_option("--out", *out, "output folder")->capture_default_str();
  command->add_option("--phi", *phi, "crank angle of the linkage drawing (radians)")->capture_default_str();
  command->callback([linkage, tasks, out, phi] { run_analyze(*linkage, *tasks, *out, *phi); });
}});

}  // namespace
}  // namespace sixbar::app
