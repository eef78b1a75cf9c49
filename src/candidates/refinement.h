#pragma once
// Refinement of a chosen generator against its target over the whole crank turn (docs/candidates.md,
// "Refinement"): the ten joint coordinates and phi_start move so that psi(phi) on the working branch comes
// closer to the target between the task positions, by Levenberg-Marquardt on the sampled error with
// Lawson's reweighting towards the smallest maximum error (C. L. Lawson, 1961; Rice & Usow, Math. Comp.
// 22, 1968). Every accepted step keeps the crank turning fully on one working branch and the transmission
// margin. The result meets the target exactly where psi - target changes sign: it is the exact
// k-point solution of those task positions, which is what continuation along the function would reach.
#include <string>
#include <vector>

#include "candidates/candidate_analysis.h"
#include "candidates/task_selection.h"
#include "mechanism/function_analysis.h"
#include "mechanism/linkage.h"

namespace sixbar::candidates {

struct RefinementOptions {
  int samples = 256;         // crank angles, equally spaced over the turn, where psi - target is measured
  int reweightings = 6;      // Lawson stages after the least-squares one
  int max_iterations = 200;  // Levenberg-Marquardt steps over all stages
  double min_transmission_margin = 0.366;  // radians: as RankingOptions, kept at every accepted step
  double max_link_length_ratio_growth = 1.5;  // the link-length ratio may grow to this times the start's
  int threads = 0;           // for the Jacobian's columns; 0: all cores
  std::string validate() const;
};

// What the analysis says of the refined linkage over its working branch (the k-point fields of
// CandidateMetrics refer to task positions, which refinement moves: `meet_phi` replaces them).
struct RefinedMetrics {
  double structural_error = 0;      // max over the working branch of |psi - target| (rad)
  double structural_error_phi = 0;  // where
  double rms_error = 0;             // root mean square over the samples
  mechanism::TransmissionAngles transmission;
  double link_length_ratio = 0;
  mechanism::Footprint footprint;
  double transmission_margin() const;
};

struct RefinedGenerator {
  mechanism::Linkage linkage;
  double phi_start = 0, psi_start = 0;  // as TaskSpec's: psi_start = f(phi_start)
  RefinedMetrics before, after;         // the chosen generator's and the refined one's
  // The crank angles (from the initial configuration, increasing, the first 0) where psi meets the target,
  // and psi there: the task positions the refined linkage generates exactly, in order.
  std::vector<double> meet_phi, meet_psi;
  int iterations = 0;  // accepted Levenberg-Marquardt steps
  bool improved() const { return after.structural_error < before.structural_error; }
};

// Refines `linkage`, chosen for `spec` (its phi_start, psi_start and target). Returns the start itself
// (iterations 0) when it cannot move: a crank that does not turn fully in one turn, a transmission margin
// already below the option's, or no step that lowers the error. Throws std::invalid_argument for options
// that do not validate.
RefinedGenerator refine_generator(const mechanism::Linkage& linkage, const TaskSpec& spec,
                                  const RefinementOptions& options = {});

}  // namespace sixbar::candidates
