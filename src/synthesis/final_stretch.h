#pragma once
// The final stretch of synthesis (synthesis/synthesize.h): from the middle point into the task in double
// (residuals in double-double where round-off shows, diverging paths stopped by the tests for infinity),
// as a sequence of passes, each with its own tracker and each handing on the paths it did not end finite:
// from a task-space set a quick pass first; the careful pass; the paths that stopped short, once more
// from where they stopped with the double-double pass; the paths still unresolved, in the cognates of
// their orbits (synthesis/cognate_rescue.h); those that stopped near the task, once more with tighter
// steps; both paths of every duplicate, with tighter steps.
#include <cstddef>
#include <vector>

#include "homotopy/homotopy.h"
#include "homotopy/solve.h"
#include "synthesis/cognate_rescue.h"
#include "synthesis/finite_orbits.h"
#include "synthesis/pass_totals.h"

namespace sixbar::synthesis {

// What every final-stretch pass reads.
struct FinalStretchInput {
  const homotopy::Homotopy& homotopy;          // the final stretch, t = 1 (middle point) -> 0 (the task)
  const homotopy::System& system;              // its system, and the task's parameters (its t = 0)
  const std::vector<homotopy::Complex>& task_parameters;
  const std::vector<homotopy::Complex>& near;  // each path's start at the middle point (by path number)
  homotopy::SolveOptions solve;                // threads, lanes, progress, remote; each pass sets its tracker
  // The final tracker's norms tell a path that diverged from one that stopped short of the task.
  const homotopy::TrackerOptions& final_tracker;
  bool task_space = false;    // from a task-space set a path at infinity is unresolved, not lost
  double final_stretch = 0;   // SynthesisOptions::final_stretch
};

// How a path that did not end finite ended: at infinity, singular, or stopped short of the task below
// large_norm.
enum class Stopped { diverged, singular_point, short_of_task };

// Paths that stopped short of the task, where they stopped: retried from there.
struct ShortOfTask {
  std::vector<std::size_t> paths;
  std::vector<homotopy::Complex> x;  // 10 values a path
  std::vector<homotopy::Complex> t;

  ShortOfTask& operator+=(const ShortOfTask& o) {
    paths.insert(paths.end(), o.paths.begin(), o.paths.end());
    x.insert(x.end(), o.x.begin(), o.x.end());
    t.insert(t.end(), o.t.begin(), o.t.end());
    return *this;
  }
};

// Paths that ended singular or stopped short for good (from a task-space set, at infinity too): tried in
// the cognates of their orbits before they are counted.
struct Unresolved {
  StoppedPath stopped;
  Stopped how;
};

struct QuickPass {
  PassCost cost;
  std::vector<std::size_t> careful;  // the paths it did not end finite nor stopped short, ascending
  ShortOfTask short_of_task;
};
// From a task-space set: every arrived path with `tracker`, quickly (in lock-step with `lockstep`).
QuickPass quick_pass(const FinalStretchInput& in, const homotopy::TrackerOptions& tracker, bool lockstep,
                     const std::vector<std::size_t>& paths, FiniteOrbits& orbits);

struct CarefulPass {
  PassCost cost;
  ShortOfTask short_of_task;
  std::vector<Unresolved> unresolved;
  LostPaths lost;
};
CarefulPass careful_pass(const FinalStretchInput& in, const homotopy::TrackerOptions& tracker,
                         const std::vector<std::size_t>& paths, FiniteOrbits& orbits);

struct RetryPass {
  PassCost cost;
  std::vector<Unresolved> unresolved;
  LostPaths lost;
};
// The paths that stopped short, from where they stopped (a badly conditioned endpoint may lie just beyond),
// then those that still do not end finite over the whole stretch again; their resumed attempt, which got
// further, is what is handed on.
RetryPass retry_pass(const FinalStretchInput& in, const homotopy::TrackerOptions& tracker, const ShortOfTask& stopped,
                     FiniteOrbits& orbits);

struct CognatePass {
  PassCost cost;
  std::size_t rescued = 0;  // SynthesisSummary::cognate_rescued
  std::vector<Unresolved> unresolved;  // as they were handed in (no cognate ended finite)
};
// The unresolved paths in the cognates of their orbits: refined with `at_task` where they ended at the
// task, tracked from the middle point with `from_middle` otherwise.
CognatePass cognate_pass(const FinalStretchInput& in, const homotopy::TrackerOptions& at_task,
                         const homotopy::TrackerOptions& from_middle, std::vector<Unresolved> unresolved,
                         FiniteOrbits& orbits);

struct LostRetrack {
  PassCost cost;
  std::size_t retracked = 0, rescued = 0;  // SynthesisSummary::lost_retracked, lost_rescued
  LostPaths lost;                          // what the paths it did not rescue are counted as
};
// The paths still unresolved after the cognates that did not diverge (singular, or stopped short of the
// task), once more from the middle point with `tracker`, the jump pass's conservative steps: the careful
// steps of the passes before can follow a neighbouring path into a nearly singular point in every member
// of an orbit alike (planted case 17 from a set whose base point had the Q_j of equally spaced positions:
// all six members of one physical orbit's path stopped at t ~ 1e-7, 6 to 19 away from it; with
// conservative steps each reached its solution, condition 6.5e11 to 6.4e12). An endpoint new to the store
// rescues its path; the rest, and the diverged paths, are counted lost as they ended before.
LostRetrack lost_retrack(const FinalStretchInput& in, const homotopy::TrackerOptions& tracker,
                         const std::vector<Unresolved>& unresolved, FiniteOrbits& orbits);

struct JumpPass {
  PassCost cost;
  std::size_t retracked = 0;        // SynthesisSummary::jump_retracked
  std::size_t duplicate_paths = 0;  // SynthesisSummary::duplicate_paths
  std::size_t twins_found = 0;      // SynthesisSummary::twins_found
  std::size_t members_tracked = 0;        // SynthesisSummary::jump_members_tracked
  std::size_t found_through_members = 0;  // SynthesisSummary::jumps_found_through_members
};
// Both paths of every duplicate arrival so far, once more with `tracker`. Where the two now end in
// different orbits, the one not stored yet is a solution the jump had hidden; paths that still share an
// orbit (or meet another path's) stay duplicates, unless deflated Newton at the task finds the missed twin
// of a near-double pair next to the point reached (homotopy/deflated_newton.h), or the other members of
// their orbits at the middle point, tracked too, reach an orbit not stored; one that does not end finite
// keeps its first result.
JumpPass jump_pass(const FinalStretchInput& in, const homotopy::TrackerOptions& tracker, FiniteOrbits& orbits);

}  // namespace sixbar::synthesis
