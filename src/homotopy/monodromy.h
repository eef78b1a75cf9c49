#pragma once
// Monodromy solving of a parameterized system F(x; p) (Duff, Hill, Jensen, Lee, Leykin & Sommars 2019;
// docs/equations.md §7): from one start pair (x0, p0), track known solutions along the edges of a graph
// of random complex parameter points; an endpoint not
// yet known at its node is a new solution there and is tracked on. The loops of the graph act on the
// solutions by monodromy; when every known solution at every node has been carried along every edge
// and nothing new appears, the set is closed under those loops; fresh verification loops then test
// saturation. With a group action, one representative per orbit is tracked.
//
// Generic over the System: knows nothing of mechanisms.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "homotopy/group_action.h"
#include "homotopy/solution_store.h"
#include "homotopy/system.h"
#include "homotopy/tracker.h"

namespace sixbar::homotopy {

class RemoteTracking;

struct MonodromyOptions {
  // The loop graph: `nodes` parameter points (the base included, 2..8), every pair joined by
  // `edges_per_pair` gamma arcs. Each orbit costs about (number of edges) paths to carry along every edge
  // once; the graph needs at least two independent loops (edges - nodes + 1 >= 2), and at most 8 edges
  // may meet at a node. The default, two nodes joined by three arcs, has two loops for three paths per
  // orbit (the complete graph on four nodes has three for six).
  int nodes = 2;
  int edges_per_pair = 3;
  // Saturation: this many consecutive fresh loops, carrying together at least verification_min_paths
  // sampled solutions (at most verification_sample per loop), must find nothing new.
  int verification_loops = 2;
  std::size_t verification_sample = 2000;
  std::size_t verification_min_paths = 200;
  // The running estimate (MonodromyProgress::estimated_orbits), when random_start_pair is set: every
  // estimate_seconds while the set grows, estimate_sample fresh start pairs (x_i, p_i) are tracked to
  // the base. Their endpoints are random solutions drawn independently of the graph's exploration; each
  // is already known with probability K/N for K known of N (Lincoln-Petersen capture-recapture,
  // docs/equations.md §7), and the last 2000 of them give N. (Probes around fresh loops were measured to be biased: a loop moves
  // solutions to nearby ones, and the graph's own loops explore by the same moves.) A probe endpoint
  // that is new joins the graph. Without random_start_pair, the estimate is the known fraction of recent
  // main-graph arrivals at the base, which runs high while the set grows.
  double estimate_seconds = 15;
  std::size_t estimate_sample = 500;
  // Writes a random solution x (num_variables()) of F(x; p) and its parameters p (num_parameters()).
  std::function<void(std::mt19937_64&, std::vector<Complex>& x, std::vector<Complex>& p)> random_start_pair;
  int threads = 0;                // 0: all cores
  std::uint64_t seed = 1;         // node parameters and gammas derive from it
  double time_budget_seconds = std::numeric_limits<double>::infinity();
  std::size_t target_orbits = 0;  // stop once this many orbits are known at the base node (0: no target)
  // With target_orbits and random_start_pair: stop there only once this many probe endpoints have
  // returned too, so that how many the estimate rests on does not depend on the threads' timing (tests).
  std::size_t target_probe_returns = 0;
  double duplicate_tolerance = 1e-7;  // relative, see SolutionStore
  double max_condition = 1e12;    // endpoints worse conditioned than this are not accepted as solutions
  TrackerOptions tracker;
  // Local threads track four paths of one arc at a time in lock-step (homotopy/lockstep_tracker.h) where
  // the system evaluates in lanes (System::has_line_lanes); retries and probes go one at a time.
  bool lockstep = true;
  // A main-graph path that fails with `tracker` is tracked once more with these (the library defaults:
  // tighter steps than a loose monodromy tracker); only a second failure counts in paths_failed.
  TrackerOptions retry_tracker;
  // Checkpointing: when `checkpoint` is set, the state is written there every checkpoint_seconds and at
  // the end; solve_monodromy(... resume=true) continues from it.
  std::filesystem::path checkpoint;
  double checkpoint_seconds = 30;
  // Draws the parameters of a new graph node; empty: independent complex Gaussians.
  std::function<std::vector<Complex>(std::mt19937_64&)> random_parameters;
  // Called from the coordinating thread about once a second and at the end.
  std::function<void(const struct MonodromyProgress&)> progress;
  // Paths tracked in other processes (MPI ranks) besides the local threads; null: local only. Must be set
  // up for the same system and outlive the run.
  RemoteTracking* remote = nullptr;
  std::size_t remote_batch = 16;  // paths per remote request
};

struct MonodromyProgress {
  std::size_t orbits = 0;           // known at the base node
  std::vector<std::size_t> orbits_per_node;
  std::size_t paths_tracked = 0, paths_failed = 0;
  std::size_t paths_skipped = 0;    // queued paths not tracked: an arrival along their arc carried them
  std::size_t paths_retried = 0;    // main-graph paths that failed once and were tracked again carefully
  std::size_t pending = 0;          // tracking tasks queued
  int edges = 0;                    // main graph edges: about this many paths per orbit
  double seconds = 0;
  double paths_per_second = 0;
  double estimated_orbits = 0;      // capture-recapture estimate of the total (0: not yet)
  std::size_t estimate_returns = 0; // probe endpoints the estimate rests on (0: from main-graph arrivals)
  double estimate_error = 0;        // its standard error (probes only)
  int verification_loops_done = 0;
};

enum class MonodromyStatus {
  saturated,        // closed under the graph and the verification loops found nothing new
  target_reached,   // options.target_orbits reached
  budget_exhausted, // time budget spent (checkpoint written if requested)
  no_start,         // the start solution does not solve F(x; p0)
};
const char* to_string(MonodromyStatus status);

struct MonodromyResult {
  MonodromyStatus status = MonodromyStatus::no_start;
  std::vector<Complex> base_parameters;
  std::vector<Complex> representatives;  // orbit representatives at the base point, row-major (count x n)
  std::size_t orbits = 0;
  int group_order = 1;
  MonodromyProgress statistics;
};

// Empty when (nodes, edges_per_pair) make a usable loop graph, else a sentence saying what is wrong.
std::string monodromy_graph_problem(int nodes, int edges_per_pair);

// Runs monodromy from the start pair. `group` may be null (trivial group).
// With resume, the state is read from options.checkpoint (which must exist and belong to the same system;
// when base_parameters is not empty it must match the checkpoint's); start_solutions may then be empty.
// Throws io::InputError for an unreadable or mismatched checkpoint, std::invalid_argument for a graph the
// options cannot make (see MonodromyOptions::nodes).
MonodromyResult solve_monodromy(const System& system, const std::vector<Complex>& base_parameters,
                                const std::vector<std::vector<Complex>>& start_solutions,
                                const GroupAction* group, const MonodromyOptions& options, bool resume = false);

}  // namespace sixbar::homotopy
