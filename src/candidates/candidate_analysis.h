#pragma once
// Every design candidate analysed over a full crank turn against the task positions and the target
// function (mechanism::analyze_function_generator), on several threads, with progress (docs/candidates.md).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "candidates/candidate_set.h"
#include "candidates/task_selection.h"
#include "mechanism/function_analysis.h"

namespace sixbar::candidates {

// The analysis of one candidate, reduced to the numbers that rank it (branches and samples are dropped:
// 30,000 candidates must fit in memory; `sixbar analyze` gives one linkage's full trace).
struct CandidateMetrics {
  bool analysed = false;          // false: degenerate linkage (see `problem`)
  std::string problem;            // why it was not analysed
  bool crank_fully_rotates = false;
  int k = 0;                      // task positions met in order on one branch (the k-point count)
  bool k_on_working_branch = false;  // that branch is the working branch (through the initial configuration)
  int working_branch_tasks = 0;   // task positions reached on the working branch
  mechanism::Defects defects;
  double structural_error = 0;          // max over the working branch of |psi - target| (rad)
  double structural_error_phi = 0;
  double structural_error_at_tasks = 0;
  mechanism::TransmissionAngles transmission;
  double link_length_ratio = 0;
  mechanism::Footprint footprint;
  int branches = 0, circuits = 0, turning_points = 0;
  // The smaller of (min transmission angle) and (pi - max transmission angle): how far the dyads stay from
  // a locked position (pi / 2 at best).
  double transmission_margin() const;
};

struct BatchOptions {
  int threads = 0;  // 0: all cores
  mechanism::AnalysisOptions analysis;
  // Trace one member of each cognate triple and take the others' transmission angles and footprint along
  // its working branch (they share psi(phi) on every branch); a member that is no image of the traced one
  // to within `cognate_tolerance` (relative, per coordinate) is traced itself.
  bool share_cognates = true;
  double cognate_tolerance = 1e-8;
  // Called now and then, from one thread at a time, with (analysed so far, total).
  std::function<void(std::size_t, std::size_t)> progress;
  std::string validate() const;
};

// metrics[i] belongs to set.candidates[i]. Consecutive candidates with the same `triple` are analysed
// together (BatchOptions::share_cognates).
std::vector<CandidateMetrics> analyze_candidates(const CandidateSet& set, const TaskSpec& spec,
                                                 const BatchOptions& options = {});

CandidateMetrics analyze_candidate(const mechanism::Linkage& linkage, const TaskSpec& spec,
                                   const mechanism::AnalysisOptions& options = {});

}  // namespace sixbar::candidates
