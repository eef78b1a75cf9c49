#pragma once
// From a joint function to a chosen generator (docs/candidates.md, "The sweep"): task-position sets with
// seeded phases and spacings, each synthesized from the generic set and its candidates analysed, pooled,
// until a candidate meets the target or the budget ends.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "candidates/evaluation.h"
#include "candidates/refinement.h"
#include "synthesis/generic_set.h"
#include "synthesis/synthesize.h"

namespace sixbar::candidates {

// The revision of the analysis, rank order and sweep that choose a generator. Raise it with any change to
// them that can change a choice: `sixbar design` then sweeps again instead of reusing an older folder.
inline constexpr int kChoiceRevision = 2;  // 2: the choice refines the best candidates

// The candidates refined after a sweep unless told otherwise (docs/candidates.md, "Refinement").
inline constexpr int kRefineCandidates = 16;

struct SearchOptions {
  int sets = 6;                   // task-position sets at most
  double budget_seconds = 900;    // no new set is started past this (wall clock)
  std::uint64_t seed = 1;         // the phases of the sets after the first two
  double tolerance = 0.02;        // radians: a usable generator with this structural error meets the target
  int threads = 0;
  EvaluationOptions evaluation;
  // After the sweep, the best-ranked candidates whose crank turns fully (one per cognate triple, at most
  // `refine_candidates`; 0: none) are refined over the turn; of those that end within 20 % of the least
  // structural error, the one with the smallest link-length ratio is chosen (docs/candidates.md).
  RefinementOptions refinement;
  int refine_candidates = kRefineCandidates;
  // Called when a set starts (index, sets) and with each stage's line of progress text.
  std::function<void(const std::string&)> log;
  std::string validate() const;
};

// The set tried at `index`: equal spacing from phi_start = 0, arclength from 0, then alternating spacings
// from seeded phases in [0, 2 pi).
TaskSelection search_selection(int index, std::uint64_t seed);

struct TaskSetTrial {
  TaskSelection selection;
  TaskSpec spec;
  Table4 table4;
  std::optional<std::size_t> best;  // index into SearchResult::pool
  synthesis::SynthesisSummary synthesis;
};

struct PooledCandidate {
  Candidate candidate;
  CandidateMetrics metrics;
  std::size_t trial = 0;  // the task-position set it came from
};

struct ChosenGenerator {
  trajectory::Joint joint = trajectory::Joint::A;
  mechanism::Linkage linkage;  // as synthesized
  TaskSpec spec;            // phi_start, psi_start, target and the task positions it was made for
  CandidateMetrics metrics;
  // The synthesized linkage refined over the turn, when refinement lowered its structural error: the
  // generator to build.
  std::optional<RefinedGenerator> refined;
  // The generator to build (refined or synthesized) turns its crank fully and keeps the transmission
  // margin with a structural error within the tolerance; the synthesized one also meets all 11 positions.
  bool meets_target = false;
  double structural_error() const { return refined ? refined->after.structural_error : metrics.structural_error; }
};

struct SearchResult {
  std::vector<TaskSetTrial> trials;
  std::vector<PooledCandidate> pool;
  std::vector<std::size_t> ranked;  // indices into pool
  std::optional<ChosenGenerator> chosen;  // empty when no candidate at all was found
  double seconds = 0;
};

// The synthesis of one task-position set; a function so that tests can plant answers without a generic set.
using Synthesizer = std::function<synthesis::SynthesisResult(const mechanism::TaskPositions&)>;

SearchResult search_generator(trajectory::Joint joint, const trajectory::FourierSeries& f, const Synthesizer& synthesize,
                              const SearchOptions& options);

// What decides the choice besides the sweep's own settings, as text for the design's stage key: the
// revision, the rank order's margin and the refinement's settings.
std::string choice_signature(const SearchOptions& options);

// The synthesizer from a generic (or task-space) set with the given options.
Synthesizer generic_set_synthesizer(const synthesis::GenericSet& generic, const synthesis::SynthesisOptions& options);

}  // namespace sixbar::candidates
