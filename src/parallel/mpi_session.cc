#include "parallel/mpi_session.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <mpi.h>

#include "concurrency/thread_count.h"
#include "parallel/messages.h"

namespace sixbar::parallel {
namespace {

std::atomic<bool> session_exists{false};

}  // namespace

bool MpiSession::launched_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

MpiSession::MpiSession(int* argc, char*** argv) {
  if (session_exists.exchange(true)) throw std::runtime_error("MPI: one MpiSession per process");
  if (!launched_by_mpirun()) return;
  int provided = 0;
  if (MPI_Init_thread(argc, argv, MPI_THREAD_MULTIPLE, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI: MPI_Init_thread failed");
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_MULTIPLE) {
    MPI_Finalize();
    active_ = false;
    throw std::runtime_error("MPI: this MPI library does not provide MPI_THREAD_MULTIPLE (provided level " +
                             std::to_string(provided) + "), which sixbar's threaded ranks need");
  }
}

MpiSession::~MpiSession() {
  if (active_) {
    if (rank_ == 0) {
      for (int r = 1; r < size_; ++r) {
        messages::Writer w;
        w.put(messages::Control::release);
        try {
          messages::send(w.bytes(), r, messages::kControlTag);
        } catch (const std::exception&) {
          // a rank that is gone needs no release; MPI_Finalize below reports real trouble
        }
      }
    }
    MPI_Finalize();
  }
  session_exists = false;
}

int rank_threads(int threads) {
  if (threads > 0) return threads;
  int local_ranks = 1;
  if (const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE")) local_ranks = std::max(1, std::atoi(local));
  return std::max(1, concurrency::available_cores() / local_ranks);
}

}  // namespace sixbar::parallel
