#include "homotopy/tracker_options.h"

#include <stdexcept>
#include <string>

namespace sixbar::homotopy {
namespace {

// Throws unless `ok`; written so that a NaN setting fails every test.
void require(bool ok, const char* setting, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("TrackerOptions: ") + setting + ": " + what);
}

void validate_step(const StepControl& s) {
  require(s.min_step > 0, "step.min_step", "must be positive");
  require(s.initial_step >= s.min_step, "step.initial_step", "must be at least step.min_step");
  require(s.max_step >= s.min_step && s.max_step <= 1, "step.max_step", "must lie in [step.min_step, 1]");
  require(s.max_steps > 0, "step.max_steps", "must be positive");
  require(s.max_first_correction > 0, "step.max_first_correction", "must be positive");
  // The step control aims the first update at predictor_target; one above the rejection bound would
  // reject every step it aims for.
  require(s.predictor_target > 0 && s.predictor_target < s.max_first_correction, "step.predictor_target",
          "must lie in (0, step.max_first_correction)");
}

void validate_corrector(const CorrectorOptions& c) {
  require(c.max_iterations >= 1, "corrector.max_iterations", "must be at least 1");
  require(c.tolerance > 0, "corrector.tolerance", "must be positive");
  require(c.residual_refinement_below >= 0, "corrector.residual_refinement_below", "must be 0 (off) or positive");
  require(c.accept_noise_below >= 0, "corrector.accept_noise_below", "must be 0 (off) or positive");
  require(c.max_noisy_rejections >= 0, "corrector.max_noisy_rejections", "must be 0 (off) or positive");
  // Only residuals in double-double make a rejection noisy.
  require(c.max_noisy_rejections == 0 || c.residual_refinement_below > 0, "corrector.max_noisy_rejections",
          "needs corrector.residual_refinement_below > 0");
}

void validate_divergence(const DivergenceTests& d) {
  require(d.stop_norm > 0, "divergence.stop_norm", "must be positive (infinite: off)");
  require(d.test_norm > 0, "divergence.test_norm", "must be positive (infinite: off)");
  require(d.test_ratio > 0 && d.test_ratio < 1, "divergence.test_ratio", "must lie in (0, 1)");
  require(d.test_samples >= 1, "divergence.test_samples", "must be at least 1");
  require(d.large_norm > 0, "divergence.large_norm", "must be positive (infinite: off)");
  require(d.large_norm_steps >= 0, "divergence.large_norm_steps", "must not be negative");
  require(d.stall_ratio >= 0 && d.stall_ratio < 1, "divergence.stall_ratio", "must lie in [0, 1) (0: off)");
  require(d.stall_window >= 1, "divergence.stall_window", "must be at least 1");
  require(d.stall_tolerance > 0, "divergence.stall_tolerance", "must be positive");
  require(d.stall_valuation < 0, "divergence.stall_valuation", "must be negative (a path to infinity)");
}

void validate_endgame(const EndgameOptions& e) {
  require(e.start > 0 && e.start <= 1, "endgame.start", "must lie in (0, 1]");
  require(e.ratio > 0 && e.ratio < 1, "endgame.ratio", "must lie in (0, 1)");
  require(e.min_radius > 0 && e.min_radius < e.start, "endgame.min_radius", "must lie in (0, endgame.start)");
  require(e.decision_radius > 0, "endgame.decision_radius", "must be positive");
  require(e.valuation_infinity < 0, "endgame.valuation_infinity", "must be negative");
  require(e.valuation_stability > 0, "endgame.valuation_stability", "must be positive");
  require(e.singular_residual > 0, "endgame.singular_residual", "must be positive");
  require(e.max_norm > 1, "endgame.max_norm", "must exceed 1");
  require(e.max_cycle_number >= 1, "endgame.max_cycle_number", "must be at least 1");
  require(e.cauchy_samples >= 3, "endgame.cauchy_samples", "must be at least 3");
  require(e.cauchy_agreement > 0, "endgame.cauchy_agreement", "must be positive");
  require(e.finish_max_steps >= 1, "endgame.finish_max_steps", "must be at least 1");
  require(e.max_finish_attempts >= 0, "endgame.max_finish_attempts", "must not be negative");
  require(e.finish_condition > 0, "endgame.finish_condition", "must be positive");
  require(e.deep_decision_radius >= 0, "endgame.deep_decision_radius", "must be 0 (off) or positive");
  require(e.deep_min_radius > 0, "endgame.deep_min_radius", "must be positive");
  require(e.deep_min_step > 0, "endgame.deep_min_step", "must be positive");
}

void validate_precision(const PrecisionOptions& p) {
  // Resuming is a way of running the double-double pass.
  require(p.double_double_pass || !p.double_double_resume, "precision.double_double_resume",
          "needs precision.double_double_pass");
  require(p.max_condition > 0, "precision.max_condition", "must be positive");
  require(p.verify_condition > 0, "precision.verify_condition", "must be positive");
  require(p.refine_tolerance > 0, "precision.refine_tolerance", "must be positive");
  require(p.refine_noise_below >= 0, "precision.refine_noise_below", "must be 0 (off) or positive");
}

}  // namespace

void TrackerOptions::validate() const {
  validate_step(step);
  validate_corrector(corrector);
  validate_divergence(divergence);
  validate_endgame(endgame);
  validate_precision(precision);
}

}  // namespace sixbar::homotopy
