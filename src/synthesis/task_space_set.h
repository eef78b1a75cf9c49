#pragma once
// The task-space set (docs/generic-set.md): every isolated nonsingular solution at one complex point of the
// task space Qb_j Q_j = Sb_j S_j = 1 (mechanism/task_space_system.h; Q_j = e^{2 pi i j/11} as equally
// spaced task positions have, S_j random), derived once from the complete
// generic set by a parameter homotopy to that point. Real tasks lie on the task space, so synthesis from
// this set tracks within it and only as many paths as a real task can have finite solutions: at a generic
// point the complete set's orbits split into those that stay finite on the task space (about 42%) and
// those whose paths go to infinity there, which synthesis from the complete set tracks and discards at
// every task.
#include <cstdint>

#include "homotopy/remote_tracking.h"
#include "synthesis/generic_set.h"
#include "synthesis/synthesize.h"

namespace sixbar::synthesis {

struct TaskSpaceSetOptions {
  int threads = 0;
  std::uint64_t seed = 1;  // the point of the task space and the homotopy's gamma
  bool progress = false;
  homotopy::RemoteTracking* remote = nullptr;  // not owned
};

// A random point of the task space: u_k = r e^{i theta}, log r ~ N(0, 0.2^2), theta uniform (as the
// complete set's parameters, random_stephenson_parameters).
std::vector<Complex> random_task_space_point(std::uint64_t seed);

// True when the set is a task-space set whose Q_j are those of equally spaced task positions (to 1e-12), as
// every task-space set this code computes; a set cached before that choice has random Q_j and serves every
// task, with longer routes to equally spaced ones.
bool at_equally_spaced_base(const GenericSet& set);

// Tracks every orbit of `full` (a set at a generic point, not a task-space set) to the task-space set's
// point for options.seed and keeps the finite nonsingular endpoints, one per orbit. The result's statistics hold the
// homotopy's summary; its status is the full set's when no path failed, ended singular or arrived twice
// (none should at a generic point of the task space), else "incomplete". Throws std::invalid_argument
// when `full` is a task-space set.
GenericSet derive_task_space_set(const GenericSet& full, const TaskSpaceSetOptions& options);

// The task-space set without the complete set: monodromy within the task space (as close_task_space_set)
// from start pairs on the task space (synthesis/task_space_start.h) tracked to the base point that
// derive_task_space_set uses for options.seed, with task-space start pairs as the estimate's probes.
// Checkpoints, resume, budget and target_orbits as compute_generic_set. Same seed, same base point, and
// (once saturated) the same orbits as the derived and closed set (docs/generic-set.md).
GenericSet compute_task_space_set(const GenericSetOptions& options);

// Closes a task-space set under monodromy within the task space: its orbits are carried around the loops
// of a graph of random task-space points (homotopy::solve_monodromy with mechanism::TaskSpaceSystem, the
// options' graph and tracker, GenericSetOptions::remote serving TaskSpaceSystem) until no loop finds a new
// orbit. New orbits are solutions the derivation missed; the result's status is the monodromy's
// (`saturated` when closed), its statistics count what was added. With options.checkpoint it writes
// checkpoints as compute_generic_set does, and with options.resume it continues from one written for this
// set (io::InputError for a checkpoint of another system or base point). target_orbits is not used.
// Throws std::invalid_argument for a set that is not a task-space set.
GenericSet close_task_space_set(const GenericSet& set, const GenericSetOptions& options);

}  // namespace sixbar::synthesis
