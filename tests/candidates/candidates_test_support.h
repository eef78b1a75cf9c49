#pragma once
// Planted design problems for the candidates tests: a linkage whose crank turns fully, its own 11 task
// positions, and a target function that is a high-order Fourier fit of its own input-output function, so
// the linkage is an 11-point solution with a structural error at the level of the fit.
#include <numbers>
#include <random>
#include <vector>

#include "candidates/task_selection.h"
#include "mechanism/function_analysis.h"
#include "support/planting.h"
#include "trajectory/fourier_fit.h"

namespace sixbar::candidates::testing {

struct PlantedDesign {
  mechanism::Linkage linkage;
  TaskSpec spec;
  double fit_rms = 0;
};

inline PlantedDesign planted_design(std::uint64_t seed, int order = 40) {
  std::mt19937_64 rng(seed);
  const auto planted = mechanism::plant_task(rng);
  if (!planted) throw std::runtime_error("no planted linkage");
  const auto psi = mechanism::output_function(planted->linkage, planted->analysis);
  constexpr int kSamples = 512;
  std::vector<double> phi(kSamples), value(kSamples);
  for (int k = 0; k < kSamples; ++k) {
    phi[k] = 2 * std::numbers::pi * k / kSamples;
    value[k] = psi(phi[k]);
  }
  const auto fit = trajectory::fit_fourier_series(phi, value, order, trajectory::FourierConvention::kPeriodic);
  PlantedDesign d;
  d.linkage = planted->linkage;
  d.fit_rms = fit.rms_residual;
  d.spec.target = fit.series;
  d.spec.phi_start = 0;
  d.spec.psi_start = fit.series.value(0);
  d.spec.tasks = planted->tasks;
  return d;
}

}  // namespace sixbar::candidates::testing
