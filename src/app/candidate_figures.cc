#include "app/candidate_figures.h"

#include <cstdio>
#include <numbers>

#include "io/linkage_drawing.h"
#include "mechanism/function_analysis.h"

namespace sixbar::app {

namespace {

io::Point2 point(mechanism::Complex z) { return {z.real(), z.imag()}; }

io::InputOutputCurves curves_of(const mechanism::FunctionAnalysis& a, const candidates::TaskSpec& spec,
                                const std::string& title) {
  io::InputOutputCurves curves;
  curves.title = title;
  for (const auto& b : a.turn.branches) {
    std::vector<io::Point2> pts;
    for (std::size_t k = 0; k < b.phi.size(); ++k) pts.push_back({b.phi[k], b.psi[k]});
    curves.branches.push_back(pts);
  }
  for (int j = 0; j < mechanism::kTaskPositions; ++j) curves.task_points.push_back({spec.tasks.phi[j], spec.tasks.psi[j]});
  constexpr int kSamples = 360;
  for (int i = 0; i <= kSamples; ++i) {
    const double phi = 2 * std::numbers::pi * i / kSamples;
    curves.target.push_back({phi, spec.target_displacement(phi)});
  }
  return curves;
}

}  // namespace

std::vector<std::string> draw_best_candidates(io::OutputFolder& out,
                                                        const candidates::Evaluation& evaluation,
                                                        const candidates::TaskSpec& spec, int count) {
  std::vector<std::string> written;
  const mechanism::TargetFunction target{[&spec](double phi) { return spec.target.value(phi); }, spec.phi_start};
  for (int r = 0; r < count && static_cast<std::size_t>(r) < evaluation.ranked.size(); ++r) {
    const std::size_t i = evaluation.ranked[static_cast<std::size_t>(r)];
    const auto& c = evaluation.set.candidates[i];
    const auto& m = evaluation.metrics[i];
    if (!m.analysed) break;
    char title[200];
    std::snprintf(title, sizeof title, "Candidate %d (%s): %d-point, structural error %.3g rad", r + 1,
                  candidates::source_name(c.source), m.k, m.structural_error);
    const auto& L = c.linkage;
    const io::LinkageSketch sketch{point(mechanism::Linkage::A), point(mechanism::Linkage::B), point(L.C), point(L.D),
                                   point(L.F), point(L.G), point(L.H), title};
    const std::string name = "best_" + std::to_string(r + 1);
    io::linkage_svg(sketch).save(out.file(name + "_linkage.svg"));
    const auto a = mechanism::analyze_function_generator(L, &spec.tasks, &target);
    io::input_output_svg(curves_of(a, spec, title)).save(out.file(name + "_psi.svg"));
    written.push_back(name + "_linkage.svg");
    written.push_back(name + "_psi.svg");
  }
  return written;
}

}  // namespace sixbar::app
