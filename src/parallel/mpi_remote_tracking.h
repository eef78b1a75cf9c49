#pragma once
// Rank 0's side of MPI path tracking (docs/mpi.md): a homotopy::RemoteTracking whose slots are the
// worker threads of the other ranks, each serving the same system (serve_remote_tracking.h). A slot's
// batch goes to its rank in one message, and the results come back in one; a path's result is bitwise
// what Tracker::track returns for it on rank 0 (same binary, same deterministic tracker).
#include <atomic>
#include <cstddef>
#include <vector>

#include "homotopy/remote_tracking.h"
#include "homotopy/system.h"
#include "parallel/mpi_session.h"

namespace sixbar::parallel {

class MpiRemoteTracking final : public homotopy::RemoteTracking {
 public:
  // Asks every other rank to serve `system` (matched by name, variables and parameters) with `threads`
  // workers each (0: each rank's share of its machine's cores, unless the rank was given a count itself),
  // and waits for all of them. Throws std::runtime_error unless this is rank 0 of an active session with
  // more than one rank, or when a rank does not serve the system (naming the rank and what it serves).
  // One at a time per process: a serving rank serves one MpiRemoteTracking until it is destroyed.
  MpiRemoteTracking(const MpiSession& session, const homotopy::System& system, int threads = 0);
  // Shuts the remote workers down; the ranks then wait for the next session or the release.
  ~MpiRemoteTracking() override;
  MpiRemoteTracking(const MpiRemoteTracking&) = delete;
  MpiRemoteTracking& operator=(const MpiRemoteTracking&) = delete;

  int slots() const override { return static_cast<int>(slots_.size()); }
  void track(int slot, const homotopy::PathJob* jobs, std::size_t count, const homotopy::TrackerOptions& options,
             bool lockstep, homotopy::PathResult* out) override;

  int ranks() const { return ranks_; }  // serving ranks
  // Paths tracked by the other ranks so far (all slots).
  std::size_t paths_tracked() const { return paths_tracked_.load(); }

 private:
  struct Slot {
    int rank, worker;
  };
  void shut_down();

  int n_ = 0, m_ = 0, ranks_ = 0;
  std::vector<Slot> slots_;
  std::atomic<std::size_t> paths_tracked_{0};
};

}  // namespace sixbar::parallel
