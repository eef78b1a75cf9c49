#pragma once
// The generic solution set of the 11-position Stephenson II problem (paper §8, docs/equations.md §3, §7): all
// isolated solutions of the synthesis system at one random complex parameter point, computed once by
// monodromy (one representative per orbit of the order-6 group), stored in a checksummed binary file
// (docs/solution-set-format.md) and reused by every synthesis.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "homotopy/monodromy.h"
#include "homotopy/set_file.h"
#include "mechanism/symmetry.h"
#include "mechanism/synthesis_system.h"
#include "synthesis/generic_set_statistics.h"
#include "synthesis/generic_set_status.h"

namespace sixbar::synthesis {

using homotopy::Complex;

struct GenericSet {
  std::vector<Complex> parameters;       // 40, the order of mechanism::SynthesisSystem
  // The parameters lie on the task space (mechanism/task_space_system.h): the set holds every isolated
  // nonsingular solution there, and it is tracked within the task space (derive_task_space_set).
  bool task_space = false;
  std::vector<Complex> representatives;  // orbit representatives, row-major, orbits() x mechanism::kNumUnknowns
  GenericSetStatus status = GenericSetStatus::kNoStart;
  double estimated_orbits = 0;           // capture-recapture estimate when it was computed (0: none)
  GenericSetStatistics statistics;

  std::size_t orbits() const { return representatives.size() / mechanism::kNumUnknowns; }
  std::size_t solutions() const { return mechanism::kOrbitSize * orbits(); }
  // The representatives one vector each (start points of paths, as homotopy::solve_monodromy takes them).
  std::vector<std::vector<Complex>> representative_rows() const {
    std::vector<std::vector<Complex>> rows(orbits());
    for (std::size_t i = 0; i < rows.size(); ++i)
      rows[i].assign(representatives.begin() + static_cast<std::ptrdiff_t>(mechanism::kNumUnknowns * i),
                     representatives.begin() + static_cast<std::ptrdiff_t>(mechanism::kNumUnknowns * (i + 1)));
    return rows;
  }
};

struct GenericSetOptions {
  int threads = 0;
  std::uint64_t seed = 1;
  double budget_seconds = 1e300;
  std::size_t target_orbits = 0;      // 0: run to saturation
  int verification_loops = 2;
  std::filesystem::path checkpoint;   // empty: no checkpoints
  double checkpoint_seconds = 30;
  bool resume = false;                // continue from `checkpoint`
  std::function<void(const homotopy::MonodromyProgress&)> progress;
  int nodes = 2, edges_per_pair = 3;  // the monodromy graph (homotopy::MonodromyOptions)
  bool lockstep = true;               // four paths of an arc at a time a thread (MonodromyOptions::lockstep)
  // Paths tracked in other processes too (MPI ranks serving mechanism::SynthesisSystem, docs/mpi.md);
  // not owned.
  homotopy::RemoteTracking* remote = nullptr;
  // Looser than the defaults: on generic complex parameters every path was measured to retrace itself
  // with these (docs/generic-set.md), with about 25% fewer steps; a jump would still land on a solution.
  homotopy::TrackerOptions tracker = monodromy_tracker_options();

  static homotopy::TrackerOptions monodromy_tracker_options() {
    homotopy::TrackerOptions o;
    o.step.predictor_target = 1e-3;
    o.step.max_first_correction = 0.05;
    o.endgame.start = 1e-6;
    // Every endpoint at a generic point is nonsingular: accept ill-conditioned ones (up to the
    // monodromy's own limit, MonodromyOptions::max_condition) without a Cauchy endgame, which was
    // measured to turn paths into a solution of condition 7e7 into "singular" (docs/generic-set.md).
    o.endgame.finish_condition = 1e12;
    return o;
  }
};

// Runs monodromy from a random start pair (or resumes). Throws io::InputError for a bad checkpoint.
// What a monodromy run of these options did, as the set file records it.
MonodromyRunStatistics monodromy_run_statistics(const homotopy::MonodromyResult& result,
                                                const GenericSetOptions& options);
GenericSet compute_generic_set(const GenericSetOptions& options);
// The monodromy's options for these (graph, tracker, budget, checkpoints, progress, remote), without the
// random parameter points and start pairs, which depend on the parameter space.
homotopy::MonodromyOptions monodromy_options(const GenericSetOptions& options);

// Atomic write / verified read; read throws io::InputError naming the file and what is wrong with it.
void save_generic_set(const std::filesystem::path& path, const GenericSet& set);
GenericSet load_generic_set(const std::filesystem::path& path);
// The checks of load_generic_set on a set file already read; `origin` names it in messages.
GenericSet generic_set_from_file(const homotopy::SetFile& file, const std::string& origin);

// The orbit of a representative at the set's parameters, as sixbar stores and exports it: the group
// images (mechanism::StephensonGroupAction order), those whose relative residual exceeds 1e-10 refined by
// Newton in double-double (the rational maps lose accuracy at badly conditioned representatives: up to
// 8e-6 on the complete set), provided the representative's own is at most 1e-6 or it is rounding-limited
// (the images of a wrong point are left wrong). The representative itself is copied as it is. Thread-safe.
class OrbitExpander {
 public:
  explicit OrbitExpander(const std::vector<Complex>& parameters);
  // Writes the members to out (60 values) and returns 6, or, where a group map is undefined (H = G),
  // the representative alone and 1. With `residuals` (6 values), also each member's relative residual
  // (mechanism::relative_residual) as written.
  int expand(const Complex* representative, Complex* out, double* residuals = nullptr) const;
  // True when Newton in double-double from x converges and moves no coordinate beyond four units in the
  // last place (of max(1, |x|)): x is an exact solution rounded to double, whatever its residual (where
  // the terms of E_j cancel, that rounding alone leaves relative residuals up to 1e-5).
  bool rounding_limited(const Complex* x) const;

 private:
  double residual_of(const Complex* x) const;
  // Newton in double-double from x (8 iterations at most); true when it converged, its point in refined.
  bool newton_double_double(const Complex* x, Complex* refined) const;
  mechanism::SynthesisSystem system_;
  mechanism::StephensonGroupAction group_;
  mechanism::Parameters p_;
  std::vector<homotopy::ComplexDD> p_dd_;
};

// Every solution: each representative's orbit of 6 (OrbitExpander), row-major (6 orbits()) x 10.
std::vector<Complex> expand_orbits(const GenericSet& set);

// Where sixbar keeps its sets: $SIXBAR_CACHE_DIR, else $XDG_CACHE_HOME/sixbar, else $HOME/.cache/sixbar;
// the complete generic set is stephenson2-generic.sxs there, the task-space set derived from it
// (synthesis/task_space_set.h) stephenson2-task-space.sxs.
std::filesystem::path cache_directory();
std::filesystem::path default_generic_set_path();
std::filesystem::path default_task_space_set_path();

// Writes DIR/solutions.csv (every solution, 20 real columns), DIR/parameters.csv (one row, 80 real
// columns Q_1..Q_10, S_1..S_10, Qb_1..Qb_10, Sb_1..Sb_10) and DIR/finite_solutions in Bertini's text
// layout (count, then each solution as one "re im" line per unknown).
void export_generic_set(const GenericSet& set, const std::filesystem::path& dir);

}  // namespace sixbar::synthesis
