# Scale-out over MPI (docs/equations.md §7): rank 0 keeps the algorithm, the other ranks track paths for it
# through homotopy::RemoteTracking. The homotopy library itself knows nothing of MPI.
sixbar_library(parallel
  SOURCES mpi_session.cc messages.cc mpi_remote_tracking.cc serve_remote_tracking.cc
  DEPS sixbar_homotopy sixbar_concurrency MPI::MPI_CXX)
