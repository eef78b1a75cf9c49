#pragma once
// The MPI side of the command line (docs/mpi.md). Under `mpirun -np N` (N > 1) main keeps ranks > 0
// serving the Stephenson II system and runs the command on rank 0 only, so only rank 0 prints or writes
// files; the commands that track Stephenson paths (generic, synthesize) ask for the other ranks with
// remote_tracking(). Without mpirun nothing changes.
#include <memory>

#include "parallel/mpi_remote_tracking.h"
#include "parallel/mpi_session.h"

namespace sixbar::app {

// The process's session, created by main before the command line is parsed.
parallel::MpiSession& mpi_session();
void set_mpi_session(parallel::MpiSession* session);

// Rank 0 with other ranks: the other ranks' workers, serving mechanism::SynthesisSystem (or, with
// task_space, mechanism::TaskSpaceSystem) with `threads` each (0: each rank's share of its machine's
// cores). Null without other ranks. The serving ranks serve both systems.
std::unique_ptr<parallel::MpiRemoteTracking> stephenson_remote_tracking(int threads, bool task_space = false);

// Local worker threads of this rank: `threads`, or with 0, all cores in a plain run and the rank's share
// of its machine under mpirun.
int local_threads(int threads);

// Ranks > 0: serve rank 0 until it is done. Returns the exit code.
int serve_stephenson_ranks();

}  // namespace sixbar::app
