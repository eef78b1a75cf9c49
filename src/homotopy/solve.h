#pragma once
// Batches of paths on all cores (docs/equations.md §7): an ordered pipeline (concurrency/ordered_pipeline.h)
// whose workers claim path indices in order, every path is tracked independently of which thread takes
// it, and the endpoints reach the sink in path order through a bounded reorder window, so millions of
// paths stream without being held in memory and the output is identical for a fixed seed whatever the
// thread count. Paths of a parameter homotopy may also go to
// another process (SolveOptions::remote, e.g. MPI ranks): they are tracked there exactly as here.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "homotopy/homotopy.h"
#include "homotopy/path_result.h"
#include "homotopy/remote_tracking.h"
#include "homotopy/system.h"
#include "homotopy/tracker.h"

namespace sixbar::homotopy {

struct SolveOptions {
  int threads = 0;  // 0 = all cores (concurrency::resolve_threads)
  // Paths tracked side by side on each thread, their Jacobians factored together (homotopy/lane_group.h):
  // 4, or 1 for one path at a time. Endpoints are the same either way. Homotopies with their own linear
  // solver (not dense LU) are tracked one path at a time.
  int lanes = 4;
  // Paths tracked four at a time in lock-step (homotopy/lockstep_tracker.h) where the homotopy evaluates
  // in lanes (Homotopy::has_lanes), lanes > 1 and start_time is not set. A path that arrives at t = 0 is
  // refined there by Tracker::refine, and kept if that finds a nonsingular endpoint; otherwise it is
  // tracked again from its start by Tracker, endgame included. One handed back on the way (past the norm
  // of the tests for infinity) is tracked on from there by Tracker::resume; one whose tracking in double failed
  // goes on to Tracker::after_failure (the double-double pass where the options ask for it). Steps add up.
  bool lockstep = false;
  // Endpoints a thread may run ahead of the oldest unfinished path (they wait in the reorder buffer for
  // path order); a worker that finds the buffer full waits for that path.
  std::size_t reorder_window = 256;
  std::uint64_t seed = 1;  // gamma is drawn from it
  // solve_total_degree tracks in projective space on a random patch (homotopy/projective_total_degree.h),
  // so that large finite roots are reached like small ones; false: the affine total-degree homotopy.
  // The tests for divergence while tracking (TrackerOptions::divergence: stop_norm, test_norm, large_norm,
  // stall_ratio) judge the tracked coordinates: they are for affine homotopies (the synthesis' parameter
  // homotopies); the endgame's tests judge the affine coordinates either way.
  bool projective = true;
  // With projective: a PolynomialSystem's equations and variables scaled by powers of ten from its
  // coefficients (homotopy/scaling.h); endpoints are reported in the original variables.
  bool scale_coefficients = true;
  // With projective: paths at infinity, not only the singular ones, are tracked once more with the deep
  // endgame (TrackerOptions::endgame.deep_at_infinity). It reaches the roots that the homotopy approaches only
  // below |t| = 1e-15 (cassou: 16 of 16 instead of 6; pb601: 18 of 18 instead of 15), at the price of
  // following every path to infinity down to |t| = 1e-24 (cyclic-6: 13 s instead of 0.2 s, cyclic-7: 99 s
  // instead of 10 s), hence off by default (docs/homotopy.md, "Projective total degree and scaling").
  bool deep_endgame = false;
  TrackerOptions tracker;
  bool progress = false;  // paths done, rate and ETA on stderr, about once a second
  double distinct_tolerance = 1e-8;  // weighted distance below which two finite endpoints coincide
  double real_tolerance = 1e-8;      // max_i |Im x_i| / max(1, |x|_inf) below which an endpoint is real
  // Paths tracked elsewhere besides the local threads (not owned): used when the homotopy is a
  // ParameterHomotopy of the system the remote side serves, one proxy thread per slot sending batches of
  // consecutive paths. The remote side tracks with the default linear solve of the system. Endpoints, the
  // summary's counts and the sink's calls are the same as without it; only the wall time changes.
  RemoteTracking* remote = nullptr;
  // Where each path starts, if not at t = 1 (retracking paths from where an earlier pass stopped them).
  // Such paths are tracked by the local threads only (the remote protocol carries start points, not t).
  std::function<Complex(std::size_t path)> start_time;
};

struct Endpoint {
  std::size_t path = 0;
  PathResult result;
  bool is_real = false;     // a success whose imaginary parts vanish (real_tolerance)
  bool duplicate = false;   // a success equal to the endpoint of an earlier path (distinct_tolerance)
};

struct SolveSummary {
  std::size_t paths = 0;
  std::size_t nonsingular_finite = 0;  // distinct successes
  std::size_t singular = 0;            // paths ending singular
  std::size_t at_infinity = 0;         // paths diverging
  std::size_t failed = 0;              // paths with a tracking failure
  std::size_t real = 0;                // distinct real successes
  std::size_t double_double = 0;       // paths retracked in double-double
  std::size_t steps = 0;               // steps of all paths, accepted and rejected, double-double included
  double seconds = 0;                  // wall time
  int threads = 0;                     // local worker threads that ran (at most one per path)
};

// Called in path order, from one thread at a time.
using EndpointSink = std::function<void(const Endpoint&)>;
// Writes the start solution of `path` into x (n values). Called concurrently from the workers.
using StartSolutionFn = std::function<void(std::size_t path, Complex* x)>;

// The gamma of the homotopies built by the solve functions for this seed: a point on the unit circle.
Complex gamma_from_seed(std::uint64_t seed);
// A per-path 64-bit random number derived from (seed, path) only (splitmix64).
std::uint64_t path_seed(std::uint64_t seed, std::size_t path);

// Tracks `num_paths` paths of h from t = 1 to t = 0 on options.threads threads.
SolveSummary track_paths(const Homotopy& h, std::size_t num_paths, const StartSolutionFn& start,
                         const SolveOptions& options, const EndpointSink& sink);

// All isolated solutions of target(x; params) = 0 from the total-degree start system.
SolveSummary solve_total_degree(const System& target, const std::vector<Complex>& params,
                                const SolveOptions& options, const EndpointSink& sink);

// Tracks start_solutions of system(x; p_start) = 0 to system(x; p_target) = 0. Throws
// std::invalid_argument when a start solution does not have num_variables() entries.
SolveSummary solve_parameter_homotopy(const System& system, const std::vector<Complex>& p_start,
                                      const std::vector<Complex>& p_target,
                                      const std::vector<std::vector<Complex>>& start_solutions,
                                      const SolveOptions& options, const EndpointSink& sink);

}  // namespace sixbar::homotopy
