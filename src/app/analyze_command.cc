// `sixbar analyze LINKAGE.json [--tasks TASKS.json] [--functions FILE --joint X] [--out DIR] [--phi RAD]`:
// a Stephenson II function generator over a full crank turn (branches, turning points, defects,
// transmission angles) with drawings.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <numbers>
#include <string>

#include "app/command.h"
#include "app/flag_checks.h"
#include "io/analysis_file.h"
#include "io/functions_file.h"
#include "io/input_error.h"
#include "io/json_file.h"
#include "io/linkage_drawing.h"
#include "io/linkage_file.h"
#include "io/output_folder.h"
#include "mechanism/function_analysis.h"

namespace sixbar::app {
namespace {

namespace fs = std::filesystem;
using mechanism::Complex;

io::Point2 point(Complex z) { return {z.real(), z.imag()}; }

struct AnalyzeOptions {
  std::string linkage, tasks, out = "out/analyze", functions, joint;
  double phi_draw = 0, phi_start = 0;
};

void run_analyze(const AnalyzeOptions& o) {
  const std::string& linkage_option = o.linkage;
  const std::string& tasks_option = o.tasks;
  const std::string& out_option = o.out;
  const double phi_draw = o.phi_draw;
  if (!std::isfinite(phi_draw)) throw io::InputError("--phi: not a finite angle");
  if (!std::isfinite(o.phi_start)) throw io::InputError("--phi-start: not a finite angle");
  if (o.functions.empty() != o.joint.empty())
    throw io::InputError("--functions and --joint go together: the target is one joint's function");
  if (!o.joint.empty() && (o.joint.size() != 1 || o.joint[0] < 'A' || o.joint[0] > 'D'))
    throw io::InputError("--joint: expected A, B, C or D, found '" + o.joint + "'");
  const io::LinkageJoints joints = io::load_linkage_file(linkage_option);
  const mechanism::Linkage linkage{joints.C, joints.D, joints.F, joints.G, joints.H};
  const std::string why = mechanism::degeneracy(linkage);
  if (!why.empty()) throw io::InputError(linkage_option + ": degenerate linkage: " + why);

  mechanism::TaskPositions tasks;
  std::optional<mechanism::TargetFunction> target;
  if (!o.functions.empty()) {
    const auto functions = std::make_shared<trajectory::JointFunctions>(io::read_functions_file(o.functions));
    const auto joint = static_cast<trajectory::Joint>(o.joint[0] - 'A');
    target = mechanism::TargetFunction{[functions, joint](double phi) { return (*functions)[joint].value(phi); },
                                       o.phi_start};
    // Without a tasks file the task positions come from the target: 11 equally spaced in phi.
    if (tasks_option.empty()) tasks = mechanism::task_positions_from_function(target->f, {o.phi_start, {}});
  }
  const bool have_tasks = !tasks_option.empty() || target.has_value();
  if (!tasks_option.empty()) {
    const io::TaskList list = io::load_tasks_file(tasks_option);
    for (int j = 0; j < mechanism::kTaskPositions; ++j) {
      tasks.phi[j] = list.phi[std::size_t(j)];
      tasks.psi[j] = list.psi[std::size_t(j)];
    }
  }
  io::OutputFolder out(out_option);  // checked before the analysis; published when every file is written
  const mechanism::FunctionAnalysis a =
      mechanism::analyze_function_generator(linkage, have_tasks ? &tasks : nullptr, target ? &*target : nullptr);

  io::write_analysis_file(out.file("analysis.json"), joints, a, have_tasks ? &tasks : nullptr);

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
  io::linkage_svg(sketch).save(out.file("linkage.svg"));

  io::InputOutputCurves curves;
  curves.title = "Input-output curve: every branch over a crank turn";
  for (const auto& b : a.turn.branches) {
    std::vector<io::Point2> pts;
    for (std::size_t k = 0; k < b.phi.size(); ++k) pts.push_back({b.phi[k], b.psi[k]});
    curves.branches.push_back(pts);
  }
  if (have_tasks)
    for (int j = 0; j < mechanism::kTaskPositions; ++j) curves.task_points.push_back({tasks.phi[j], tasks.psi[j]});
  io::input_output_svg(curves).save(out.file("input_output.svg"));
  out.publish();
  const fs::path analysis_path = out.path("analysis.json"), linkage_figure = out.path("linkage.svg"),
                 curve_figure = out.path("input_output.svg");

  std::printf("sixbar analyze: %s\n", linkage_option.c_str());
  std::printf("  %zu branches on %d circuits, %zu turning points (sextic solved at %d crank angles)\n",
              a.turn.branches.size(), a.turn.num_circuits, a.turn.turning_points.size(), a.turn.samples);
  std::printf("  crank fully rotates on the working branch: %s\n", a.crank_fully_rotates ? "yes" : "no");
  if (have_tasks) {
    std::printf("  %d-point mechanism; defects: circuit %s, branch %s, order %s, %d unreached\n",
                a.task_points_reached, a.defects.circuit ? "yes" : "no", a.defects.branch ? "yes" : "no",
                a.defects.order ? "yes" : "no", a.defects.unreached);
    std::printf("  structural error at the task points: %.3g rad\n", a.structural_error_at_tasks);
    if (a.structural_error)
      std::printf("  structural error against f_%s over the working branch: %.3g rad (at phi = %.3f)\n",
                  o.joint.c_str(), *a.structural_error, a.structural_error_phi);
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
  auto o = std::make_shared<AnalyzeOptions>();
  command->add_option("linkage", o->linkage, "LINKAGE.json: {\"C\": [re, im], ..., \"H\": [...]} with A = 0, B = 1")
      ->required()
      ->check(non_empty());
  command->add_option("--tasks", o->tasks, "TASKS.json: {\"phi\": [...], \"psi\": [...]}, 11 entries from (0, 0)")
      ->check(non_empty());
  command->add_option("--functions", o->functions, "functions file (sixbar fit) holding the target joint function")
      ->check(non_empty());
  command->add_option("--joint", o->joint, "which joint function of --functions is the target: A, B, C or D")
      ->check(non_empty());
  command->add_option("--phi-start", o->phi_start, "the target's crank angle at the linkage's phi = 0 (radians)")
      ->capture_default_str()
      ->check(finite_number());
  command->add_option("--out", o->out, "output folder")->capture_default_str()->check(non_empty());
  command->add_option("--phi", o->phi_draw, "crank angle of the linkage drawing (radians)")
      ->capture_default_str()
      ->check(finite_number());
  command->callback([o] { run_analyze(*o); });
}});

}  // namespace
}  // namespace sixbar::app
