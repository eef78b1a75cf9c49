#pragma once
// The MPI environment of one process (docs/equations.md §7, docs/mpi.md). Under mpirun / mpiexec (OpenMPI, or
// any launcher that sets the PMIx / PMI variables) it initializes MPI with MPI_THREAD_MULTIPLE, because
// rank 0's tracking threads and a serving rank's workers each talk to MPI themselves; started any other
// way it leaves MPI alone and the process is rank 0 of 1, so a plain run is unchanged.
namespace sixbar::parallel {

class MpiSession {
 public:
  // At most one per process (MPI initializes once). Throws std::runtime_error when MPI cannot start or
  // lacks MPI_THREAD_MULTIPLE.
  MpiSession(int* argc, char*** argv);
  // On rank 0, first releases the serving ranks still waiting for work (serve_remote_tracking returns
  // false there); then MPI_Finalize on every rank.
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool active() const { return active_; }  // MPI initialized (started by mpirun)
  int rank() const { return rank_; }
  int size() const { return size_; }

  // True when the environment says this process was started by an MPI launcher.
  static bool launched_by_mpirun();

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

// Worker threads for one rank: `threads` when positive, else the rank's share of its machine's cores,
// concurrency::available_cores() / (ranks on this machine, OpenMPI's OMPI_COMM_WORLD_LOCAL_SIZE), at least 1.
int rank_threads(int threads);

}  // namespace sixbar::parallel
