#pragma once
// Paths tracked in another process (MPI ranks, docs/equations.md §7): the homotopy library only knows this
// interface; src/parallel implements it over MPI. A job is one path of a gamma-trick parameter homotopy
// (homotopy/parameter_homotopy.h) of the system the remote side was set up with; its result is what
// Tracker::track would return for it here, so remote and local paths are interchangeable.
#include <complex>
#include <cstddef>

#include "homotopy/path_result.h"
#include "homotopy/tracker.h"

namespace sixbar::homotopy {

using Complex = std::complex<double>;

struct PathJob {
  const Complex* p_start;   // num_parameters() values
  const Complex* p_target;  // num_parameters() values
  Complex gamma;
  const Complex* x;         // the start point, num_variables() values
};

class RemoteTracking {
 public:
  virtual ~RemoteTracking() = default;
  // How many batches may be in flight at once; slot indices run over 0..slots()-1.
  virtual int slots() const = 0;
  // Tracks `count` jobs remotely with `options` and writes their results to out[0..count). Blocking. Called
  // concurrently from up to slots() threads, each passing its own slot. Throws std::runtime_error when the
  // remote side is gone. With `lockstep` the jobs (of one homotopy) are tracked as SolveOptions::lockstep
  // tracks them here (LockstepTracker, conclude_lockstep_path), so that they end bit for bit as they would
  // here.
  virtual void track(int slot, const PathJob* jobs, std::size_t count, const TrackerOptions& options, bool lockstep,
                     PathResult* out) = 0;
};

}  // namespace sixbar::homotopy
