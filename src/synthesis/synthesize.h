#pragma once
// Synthesis of a task from the generic set (paper §8): the gamma-trick parameter homotopy from the generic
// parameters to the task's, one path per orbit representative, endpoints expanded by the group (the maps
// commute with the homotopy, docs/equations.md §3), then the physical solutions (xb = conj(x)) as linkages. From
// a task-space set (GenericSet::task_space, synthesis/task_space_set.h) the homotopy runs within the task
// space (synthesis/tracking_space.h, synthesis/route.h) and nearly every path ends finite.
#include <array>
#include <cstdint>
#include <vector>

#include "homotopy/solve.h"
#include "mechanism/linkage.h"
#include "mechanism/synthesis_system.h"
#include "synthesis/generic_set.h"
#include "synthesis/tracker_presets.h"

namespace sixbar::synthesis {

// The trackers are the presets of synthesis/tracker_presets.h; a caller that changes one setting in all the
// trackers of a stretch does so through first_stretch_trackers() / final_stretch_trackers().
struct SynthesisOptions {
  int threads = 0;
  int lanes = 4;  // paths side by side on each thread (homotopy::SolveOptions::lanes)
  // The first stretch and, from a task-space set, the quick final pass four paths at a time in lock-step
  // (homotopy::SolveOptions::lockstep); the other passes are tracked by Tracker alone.
  bool lockstep = true;
  std::uint64_t seed = 1;  // the gamma of the homotopy (candidate 0 of the route pilot)
  // The route pilot (synthesis/route_pilot.h): this many candidate gammas, each tried on a sample of
  // min(pilot_paths, orbits / pilot_share) paths; 1: the seed's gamma, no pilot. From the task-space set
  // the pilot takes 1-2% of a synthesis (8 x 256 paths over both stretches).
  int route_candidates = 8;
  std::size_t pilot_paths = 256;
  std::size_t pilot_share = 64;
  bool progress = false;
  double physical_tolerance = 1e-6;    // relative, mechanism::is_physical
  double duplicate_tolerance = 1e-7;   // relative, distinct finite solutions
  double final_stretch = 0.05;         // the last fraction of the arc (in t) tracked with `final_tracker`
  int retry_max_steps = 3000;          // per pass, in the retry (double, then double-double) of a stopped path
  homotopy::TrackerOptions tracker = kFirstStretchTracker;              // the first stretch
  homotopy::TrackerOptions first_retry_tracker = kFirstRetryTracker;    // first-stretch failures and duplicates
  homotopy::TrackerOptions first_tight_tracker = kFirstTightTracker;    // what the retry tracker left colliding
  // The final stretch. A path that ends beyond its stop_norm (|x|_inf, |AB| = 1), or runs out of steps
  // beyond its large_norm, is counted at infinity, not retried.
  homotopy::TrackerOptions final_tracker = kFinalStretchTracker;
  // The final stretch from a task-space set (GenericSet::task_space), whose paths nearly all end finite.
  // Its retries of paths that stopped short get task_space_retry_max_steps steps per pass (its
  // double-double pass resumes where double stopped): badly conditioned planted linkages need more than
  // the complete set's 3000 (docs/benchmarks.md).
  homotopy::TrackerOptions task_space_final_tracker = kTaskSpaceFinalTracker;
  // The quick first pass over the final stretch from a task-space set; the paths it does not end finite
  // are tracked again with task_space_final_tracker.
  homotopy::TrackerOptions task_space_quick_tracker = kTaskSpaceQuickTracker;
  int task_space_retry_max_steps = 30000;
  // Both paths of every duplicate (two paths that ended in one orbit) are tracked over the final stretch
  // once more with this (from a task-space set, with task_space_jump_tracker).
  homotopy::TrackerOptions jump_tracker = kJumpTracker;
  homotopy::TrackerOptions task_space_jump_tracker = kTaskSpaceJumpTracker;
  // Start each final-stretch path from the cognate of smallest condition number at the middle point
  // (synthesis/cognate_choice.h); false: from the member the set stores (the same orbits, more steps).
  bool best_conditioned_start = true;
  // Keep every finite nonsingular orbit's first endpoint (SynthesisResult::finite).
  bool keep_finite = false;
  // Paths tracked in other processes too (MPI ranks serving mechanism::SynthesisSystem, docs/mpi.md);
  // not owned. The result is the same with or without it.
  homotopy::RemoteTracking* remote = nullptr;

  // The trackers of each stretch, to change one setting in all of them.
  std::array<homotopy::TrackerOptions*, 3> first_stretch_trackers() {
    return {&tracker, &first_retry_tracker, &first_tight_tracker};
  }
  std::array<homotopy::TrackerOptions*, 5> final_stretch_trackers() {
    return {&final_tracker, &task_space_final_tracker, &task_space_quick_tracker, &jump_tracker,
            &task_space_jump_tracker};
  }
  // Throws std::invalid_argument for a tracker or a count out of range (homotopy::TrackerOptions::validate).
  void validate() const;
};

struct SynthesisSummary {
  std::size_t paths = 0;               // paths tracked: one per orbit representative
  std::size_t finite_nonsingular = 0;  // distinct finite nonsingular solutions after orbit expansion
  std::size_t physical = 0;            // distinct physical solutions (each linkage in both labellings)
  std::size_t at_infinity = 0, singular = 0, failed = 0;  // paths
  std::size_t double_double = 0;       // paths retracked in double-double
  std::size_t first_retracked = 0;     // first-stretch paths retracked (failed, or landed on another's point)
  std::size_t first_colliding = 0;     // first-stretch paths that still share an orbit after their retrack
  std::size_t first_through_cognates = 0;  // first-stretch paths failed for good whose orbit a cognate reached
  std::size_t final_careful = 0;       // final-stretch paths the quick pass left to the careful one
  std::size_t final_retried = 0;       // final-stretch paths retried from where they stopped
  // Paths whose finite nonsingular endpoint another path had reached first (counted in neither
  // finite_nonsingular nor the other columns), after both paths of each were retracked with tighter step
  // control (jump_retracked of them): each is a path that jumped, and a solution missed.
  std::size_t duplicate_paths = 0;
  std::size_t jump_retracked = 0;
  // Duplicates resolved by deflated Newton at the task (homotopy/deflated_newton.h): the second solution
  // of a near-double pair found next to the point both paths reached; not counted in duplicate_paths.
  std::size_t twins_found = 0;
  // Then the other five orbit members (at the middle point) of both paths of each remaining duplicate
  // are tracked: the orbits they reach that were not stored (jumps_found_through_members), each
  // resolving one duplicate.
  std::size_t jump_members_tracked = 0, jumps_found_through_members = 0;
  // Paths that ended singular or stopped short of the task (or at infinity, from a task-space set) in the
  // member of their orbit that they tracked, and finite nonsingular in one of its cognates
  // (synthesis/cognate_rescue.h); counted in finite_nonsingular.
  std::size_t cognate_rescued = 0;
  // Paths still unresolved after the cognates that had not diverged, tracked once more from the middle
  // point with the jump pass's conservative steps (lost_retracked), and those that so reached an orbit not
  // stored (lost_rescued; counted in finite_nonsingular).
  std::size_t lost_retracked = 0, lost_rescued = 0;
  double seconds = 0;  // the whole synthesis, wall clock
  double seconds_first = 0, seconds_final = 0;  // the two stretches' tracking (retries included)
  // Of seconds_final: the careful pass (from a task-space set, over the paths the quick pass did not end
  // finite), the retries of paths that stopped short of the task, and the jump pass.
  double seconds_final_careful = 0, seconds_final_retries = 0, seconds_final_jumps = 0;
  double seconds_final_cognates = 0;  // the cognates of paths that did not end finite (cognate_rescued)
  double seconds_final_lost = 0;      // the retrack of lost_retracked
  // The two stretches' steps, accepted and rejected, over all their passes: the work done, which unlike
  // the seconds does not move with the machine's speed.
  std::size_t steps_first = 0, steps_final = 0;
  // The route pilot: the seed of the gamma tracked (SynthesisOptions::seed with one candidate repeats the
  // run), its candidate index, and the pilot's seconds (in `seconds`).
  std::uint64_t route_seed = 0;
  int route_candidate = 0;
  std::size_t pilot_paths = 0;  // the pilot's sample, paths a candidate (0: no pilot ran)
  double seconds_pilot = 0;
};

struct PhysicalSolution {
  mechanism::Linkage linkage;
  std::size_t path = 0;   // the orbit representative's path
  int member = 0;         // index in mechanism::orbit order
  double residual = 0;    // mechanism::relative_residual at the task
  double condition = 0;   // of the path's endpoint
};

// A finite nonsingular endpoint that landed on a stored point of another path's orbit (before the jump
// pass): the data that tells a jump from a singular point or two solutions closer than the tolerance.
struct DuplicateArrival {
  std::size_t path = 0;        // the arriving path
  std::size_t other_path = 0;  // the path whose orbit holds the point
  double distance = 0;         // max_k |x_k - y_k| / max(1, max_k |x_k|) to the stored point
  double condition = 0;        // of the arriving endpoint
};

struct SynthesisResult {
  SynthesisSummary summary;
  std::vector<PhysicalSolution> linkages;
  std::vector<DuplicateArrival> duplicates;  // every duplicate arrival of the passes before the jump pass
  // With SynthesisOptions::keep_finite: one endpoint per finite nonsingular orbit, row-major, orbits x 10
  // (finite_nonsingular / 6 orbits where every orbit has 6 members).
  std::vector<Complex> finite;
};

SynthesisResult synthesize(const mechanism::Parameters& task, const GenericSet& generic, const SynthesisOptions& options);

}  // namespace sixbar::synthesis
