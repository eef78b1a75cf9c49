#include "app/mpi_context.h"

#include <stdexcept>

#include "mechanism/synthesis_system.h"
#include "mechanism/task_space_system.h"
#include "parallel/serve_remote_tracking.h"

namespace sixbar::app {
namespace {

parallel::MpiSession* current = nullptr;

}  // namespace

parallel::MpiSession& mpi_session() {
  if (!current) throw std::logic_error("sixbar: no MPI session (main sets it up)");
  return *current;
}

void set_mpi_session(parallel::MpiSession* session) { current = session; }

std::unique_ptr<parallel::MpiRemoteTracking> stephenson_remote_tracking(int threads, bool task_space) {
  const parallel::MpiSession& session = mpi_session();
  if (session.size() < 2) return nullptr;
  const mechanism::SynthesisSystem system;
  const mechanism::TaskSpaceSystem task_space_system;
  return std::make_unique<parallel::MpiRemoteTracking>(
      session, task_space ? static_cast<const homotopy::System&>(task_space_system) : system, threads);
}

int local_threads(int threads) { return mpi_session().size() > 1 ? parallel::rank_threads(threads) : threads; }

int serve_stephenson_ranks() {
  const mechanism::SynthesisSystem system;
  const mechanism::TaskSpaceSystem task_space_system;
  while (parallel::serve_remote_tracking({&system, &task_space_system})) {
  }
  return 0;
}

}  // namespace sixbar::app
