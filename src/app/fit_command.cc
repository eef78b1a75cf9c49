// `sixbar fit [--motion FILE] [--out DIR] [--wrist-angle table|auto]`: a target motion in, Fourier joint
// functions out (paper §4-6); psi_D from Table 3 or from the wingtip points (docs/kinematics.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/flag_checks.h"
#include "io/functions_file.h"
#include "io/input_error.h"
#include "io/motion_file.h"
#include "io/output_folder.h"
#include "io/svg.h"
#include "trajectory/joint_function_fit.h"
#include "trajectory/wrist_angle_fit.h"

namespace sixbar::app {
namespace {

namespace fs = std::filesystem;
using trajectory::Joint;

// Where psi_D comes from: the motion's wrist-angle samples (Table 3) or the wingtip points.
enum class WristAngleSource { kTable, kAuto };

// The psi_D samples drawn and written: Table 3's, or the wingtip least-squares ones of --wrist-angle auto.
struct WristAngleSamplesUsed {
  const std::vector<double>* phi;
  const std::vector<double>* psi_D;
  const char* label;
};

constexpr std::size_t kRegeneratedPoints = 720;  // Fig. 3's regenerated path
constexpr int kCurvePoints = 720;                // Fig. 4's fitted curves

const std::vector<double>* samples_of(const trajectory::JointSamples& s, Joint j) {
  switch (j) {
    case Joint::A: return &s.psi_A;
    case Joint::B: return &s.psi_B;
    case Joint::C: return &s.psi_C;
    case Joint::D: break;
  }
  return nullptr;
}

void write_samples_csv(const fs::path& path, const WristAngleSamplesUsed& wrist_angle,
                       const trajectory::JointFunctionFit& fit) {
  std::ofstream out(path);
  if (!out) throw io::InputError(path.string() + ": cannot write file");
  out << "joint,k,phi,sample,fit\n";
  char line[160];
  for (Joint j : trajectory::kJoints) {
    const std::vector<double>* psi = samples_of(fit.samples, j);
    const std::vector<double>& phi = psi ? fit.samples.phi : *wrist_angle.phi;
    if (!psi) psi = wrist_angle.psi_D;
    for (std::size_t k = 0; k < phi.size(); ++k) {
      std::snprintf(line, sizeof line, "%c,%zu,%.9g,%.9g,%.9g\n", trajectory::joint_letter(j), k + 1, phi[k],
                    (*psi)[k], fit.functions[j].value(phi[k]));
      out << line;
    }
  }
  if (!out) throw io::InputError(path.string() + ": write failed");
}

// Fig. 3: the discretized wrist path P_k and the path regenerated from f_A, f_B, f_C, in two views.
void write_wrist_path_figure(const fs::path& path, const trajectory::Motion& motion,
                             const trajectory::JointFunctionFit& fit) {
  const auto regenerated = trajectory::regenerate_wrist_path(motion.chain, fit.functions, kRegeneratedPoints);
  struct View {
    const char* title;
    int h, v;  // coordinate indices drawn horizontally and vertically
    const char* h_label;
    const char* v_label;
  };
  const View views[] = {{"front view (x-z)", 0, 2, "x (in)", "z (in)"},
                        {"top view (x-y)", 0, 1, "x (in)", "y (in)"}};
  io::SvgDocument doc(1000, 520);
  doc.text({500, 20}, "Wrist path: discretized P_k (black) and regenerated from the Fourier fits (blue)", 14, "middle");
  double left = 0;
  for (const View& view : views) {
    io::Chart chart;
    chart.title = view.title;
    chart.x_label = view.h_label;
    chart.y_label = view.v_label;
    chart.equal_aspect = true;
    io::ChartSeries discrete{{}, {}, "P_k", {"black", 1.0, ""}, true, 1.2};
    for (const auto& p : fit.samples.points) discrete.x.push_back(p[view.h]), discrete.y.push_back(p[view.v]);
    io::ChartSeries fitted{{}, {}, "from f_A, f_B, f_C", {"#1f5fd0", 1.6, ""}, false, 2.5};
    for (const auto& p : regenerated) fitted.x.push_back(p[view.h]), fitted.y.push_back(p[view.v]);
    fitted.x.push_back(fitted.x.front());
    fitted.y.push_back(fitted.y.front());
    io::ChartSeries vertices{{}, {}, "W_i (Table 1)", {"#c03030", 1.0, ""}, true, 3.5};
    for (const auto& p : motion.wrist) vertices.x.push_back(p[view.h]), vertices.y.push_back(p[view.v]);
    chart.add(std::move(discrete));
    chart.add(std::move(fitted));
    chart.add(std::move(vertices));
    chart.draw(doc, left, 30, 500, 490);
    left += 500;
  }
  doc.save(path);
}

// Fig. 4: each joint's samples and its fitted curve against phi.
void write_joint_functions_figure(const fs::path& path, const WristAngleSamplesUsed& wrist_angle,
                                  const trajectory::JointFunctionFit& fit) {
  io::SvgDocument doc(1000, 760);
  doc.text({500, 20}, "Joint angle samples (black) and Fourier fits (gray) against the crank angle", 14, "middle");
  for (Joint j : trajectory::kJoints) {
    const int index = static_cast<int>(j);
    const char letter = trajectory::joint_letter(j);
    io::Chart chart;
    chart.title = std::string("psi_") + letter + " = f_" + letter + "(phi), order " +
                  std::to_string(fit.functions[j].order());
    chart.x_label = "phi (rad)";
    chart.y_label = std::string("psi_") + letter + " (rad)";
    const std::vector<double>* psi = samples_of(fit.samples, j);
    const std::vector<double>& phi = psi ? fit.samples.phi : *wrist_angle.phi;
    if (!psi) psi = wrist_angle.psi_D;
    io::ChartSeries samples{phi, *psi, j == Joint::D ? wrist_angle.label : "samples", {"black", 1.0, ""},
                            true, j == Joint::D ? 2.5 : 1.2};
    io::ChartSeries curve{{}, {}, "Fourier fit", {"#888", 1.8, ""}, false, 2.5};
    for (int i = 0; i <= kCurvePoints; ++i) {
      const double p = 2 * std::numbers::pi * i / kCurvePoints;
      curve.x.push_back(p);
      curve.y.push_back(fit.functions[j].value(p));
    }
    chart.add(std::move(curve));
    chart.add(std::move(samples));
    chart.draw(doc, 500.0 * (index % 2), 30 + 365.0 * (index / 2), 500, 365);
  }
  doc.save(path);
}

// Throws InputError naming the motion file when psi_D cannot be chosen from its wingtip points.
void throw_if_failed(const trajectory::WristAngleFit& wrist, const std::string& origin) {
  using Status = trajectory::WristAngleFitStatus;
  switch (wrist.status) {
    case Status::kSuccess: return;
    case Status::kNoWingtip:
      throw io::InputError(origin + ": wingtip: --wrist-angle auto needs one wingtip point per wrist point");
    case Status::kJointFitFailed: throw io::InputError(origin + ": the fit of psi_A..psi_C failed");
    case Status::kUndetermined:
      throw io::InputError(origin + ": wingtip[" + std::to_string(wrist.bad_point) +
                           "]: lies on the axis of the wrist joint, so every psi_D is equally near");
    case Status::kWinds:
      throw io::InputError(origin + ": wingtip: the nearest psi_D turns a whole revolution over the period");
    case Status::kFitFailed: throw io::InputError(origin + ": wingtip: the Fourier fit of psi_D failed");
  }
}

void print_wingtip_errors(const char* heading, const std::vector<trajectory::WingtipError>& wingtip) {
  std::printf("  wingtip, psi_D %s: distance to V_i in inches\n", heading);
  std::printf("     i   phi      out of plane   best rigid   with f_A..f_D\n");
  double worst = 0;
  for (std::size_t i = 0; i < wingtip.size(); ++i) {
    std::printf("    %2zu   %6.3f   %10.3f   %10.3f   %12.3f\n", i + 1, wingtip[i].phi, wingtip[i].out_of_plane,
                wingtip[i].best_rigid, wingtip[i].fitted);
    worst = std::max(worst, wingtip[i].fitted);
  }
  std::printf("    the chain with f_A..f_D misses the wingtip points by up to %.3f in\n", worst);
}

void print_summary(const fs::path& motion_path, const trajectory::Motion& motion,
                   const trajectory::JointFunctionFit& fit, const trajectory::WristAngleFit* wrist) {
  std::printf("sixbar fit: %s\n", motion_path.string().c_str());
  std::printf("  wrist points %zu, spacing %g, n = %zu discretized points, branch %s\n", motion.wrist.size(),
              motion.spacing, fit.samples.points.size(),
              motion.branch == kinematics::IkBranch::kMinus ? "minus" : "plus");
  for (Joint j : trajectory::kJoints) {
    const std::size_t samples = j != Joint::D ? fit.samples.points.size()
                                : wrist           ? wrist->psi_D.size()
                                                  : motion.wrist_angle.phi.size();
    std::printf("  psi_%c: order %d, %zu samples, RMS residual %.6f rad%s\n", trajectory::joint_letter(j),
                fit.functions[j].order(), samples, fit.rms_residual[static_cast<std::size_t>(j)],
                j == Joint::D && wrist ? (wrist->interpolates ? " (wingtip least squares; the smoothest series"
                                                                " through them)"
                                                              : " (wingtip least squares)")
                                       : "");
  }
}

void run_fit(const std::string& motion_option, const std::string& out_option, WristAngleSource source) {
  const fs::path motion_path = motion_option.empty() ? fs::path(data_path("magpie/motion.json")) : fs::path(motion_option);
  const trajectory::Motion motion = io::read_motion_file(motion_path);
  io::OutputFolder out(out_option);  // checked before the fit; published only when every file is written
  trajectory::JointFunctionFit fit = trajectory::fit_joint_functions(motion);
  io::throw_if_failed(fit, motion, motion_path.string());
  const auto table_wingtip = trajectory::rigid_wingtip_errors(motion, fit);
  trajectory::WristAngleFit wrist;
  WristAngleSamplesUsed used{&motion.wrist_angle.phi, &motion.wrist_angle.psi_D, "Table 3 samples"};
  if (source == WristAngleSource::kAuto) {
    wrist = trajectory::fit_wrist_angle_to_wingtip(motion, fit);
    throw_if_failed(wrist, motion_path.string());
    fit.functions.psi_D = wrist.series;
    fit.rms_residual[static_cast<std::size_t>(Joint::D)] = wrist.rms_residual;
    used = {&wrist.phi, &wrist.psi_D, "nearest to V_i"};
  }

  io::write_functions_file(out.file("functions.json"), fit.functions);
  write_samples_csv(out.file("samples.csv"), used, fit);
  write_wrist_path_figure(out.file("wrist_path.svg"), motion, fit);
  write_joint_functions_figure(out.file("joint_functions.svg"), used, fit);
  out.publish();
  const fs::path functions_path = out.path("functions.json"), samples_path = out.path("samples.csv");
  const fs::path path_figure = out.path("wrist_path.svg"), joints_figure = out.path("joint_functions.svg");

  print_summary(motion_path, motion, fit, source == WristAngleSource::kAuto ? &wrist : nullptr);
  if (!table_wingtip.empty()) {
    std::printf("  wingtip (rigid TRR, l3 = %g; docs/kinematics.md)\n", motion.chain.l3);
    print_wingtip_errors("from Table 3 (the motion's wrist_angle)", table_wingtip);
    if (source == WristAngleSource::kAuto)
      print_wingtip_errors("from the wingtip points (--wrist-angle auto)",
                           trajectory::rigid_wingtip_errors(motion, fit));
    std::printf("  a rigid TRR keeps the wingtip in the wrist's plane through the y-axis, so some V_i are out of\n"
                "  its reach; the paper shaped psi_D with a compliant hand wing\n");
  }
  std::printf("  wrote %s\n        %s\n        %s\n        %s\n", functions_path.string().c_str(),
              samples_path.string().c_str(), path_figure.string().c_str(), joints_figure.string().c_str());
}

const CommandRegistration registration({"fit", 10, [](CLI::App& app) {
  auto* command = app.add_subcommand("fit", "Fit Fourier joint functions to a target motion (paper §4-6, Table 2)");
  auto motion = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("out/fit");
  command->add_option("--motion", *motion, "motion file (JSON, docs/motion-file.md); default: the built-in magpie")
      ->check(non_empty());
  command->add_option("--out", *out, "output folder")->capture_default_str()->check(non_empty());
  auto wrist_angle = std::make_shared<std::string>("table");
  command->add_option("--wrist-angle", *wrist_angle,
                      "psi_D from the motion's wrist_angle samples (table, Table 3) or chosen so that the rigid "
                      "chain's wingtip comes nearest to the wingtip points (auto)")
      ->check(CLI::IsMember({"table", "auto"}))
      ->capture_default_str();
  command->callback([motion, out, wrist_angle] {
    run_fit(*motion, *out, *wrist_angle == "auto" ? WristAngleSource::kAuto : WristAngleSource::kTable);
  });
}});

}  // namespace
}  // namespace sixbar::app
