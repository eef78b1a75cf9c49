#include "parallel/mpi_remote_tracking.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "parallel/messages.h"

namespace sixbar::parallel {

using homotopy::Complex;

MpiRemoteTracking::MpiRemoteTracking(const MpiSession& session, const homotopy::System& system, int threads)
    : n_(system.num_variables()), m_(system.num_parameters()) {
  if (!session.active() || session.size() < 2)
    throw std::runtime_error("MPI remote tracking needs an MPI run with at least 2 ranks (mpirun -np N, N >= 2)");
  if (session.rank() != 0) throw std::runtime_error("MPI remote tracking runs on rank 0; the other ranks serve");
  ranks_ = session.size() - 1;
  for (int r = 1; r <= ranks_; ++r) {
    messages::Writer w;
    w.put(messages::Control::serve);
    w.put(static_cast<std::int32_t>(threads));
    w.put(static_cast<std::int32_t>(n_));
    w.put(static_cast<std::int32_t>(m_));
    w.put_string(system.name());
    messages::send(w.bytes(), r, messages::kControlTag);
  }
  std::string errors;
  for (int r = 1; r <= ranks_; ++r) {
    const std::vector<char> bytes = messages::receive(r, messages::kHelloTag);
    messages::Reader in(bytes);
    const bool ok = in.get<std::int32_t>() != 0;
    const int workers = in.get<std::int32_t>();
    const std::string text = in.get_string();
    if (!ok) {
      errors += (errors.empty() ? "" : "; ") + ("rank " + std::to_string(r) + ": " + text);
      continue;
    }
    for (int k = 0; k < workers; ++k) slots_.push_back({r, k});
  }
  if (!errors.empty()) {
    shut_down();
    throw std::runtime_error("MPI: " + errors);
  }
}

MpiRemoteTracking::~MpiRemoteTracking() {
  try {
    shut_down();
  } catch (const std::exception&) {
    // a rank that is gone needs no shutdown
  }
}

void MpiRemoteTracking::shut_down() {
  for (const Slot& s : slots_) {
    messages::Writer w;
    w.put(messages::Batch::shutdown);
    messages::send(w.bytes(), s.rank, messages::kWorkerTag + s.worker);
  }
  slots_.clear();
}

void MpiRemoteTracking::track(int slot, const homotopy::PathJob* jobs, std::size_t count,
                              const homotopy::TrackerOptions& options, bool lockstep, homotopy::PathResult* out) {
  if (slot < 0 || slot >= slots()) throw std::out_of_range("MPI remote tracking: no slot " + std::to_string(slot));
  const Slot s = slots_[static_cast<std::size_t>(slot)];
  const std::size_t m = static_cast<std::size_t>(m_), n = static_cast<std::size_t>(n_);
  messages::Writer w;
  w.put(messages::Batch::track);
  w.put(static_cast<std::uint64_t>(count));
  w.put(options);
  w.put(static_cast<std::uint8_t>(lockstep));
  // Consecutive jobs usually share their parameters (one homotopy, or one monodromy edge): sent once.
  for (std::size_t k = 0; k < count; ++k) {
    const homotopy::PathJob& job = jobs[k];
    const bool same = k > 0 && std::memcmp(job.p_start, jobs[k - 1].p_start, m * sizeof(Complex)) == 0 &&
                      std::memcmp(job.p_target, jobs[k - 1].p_target, m * sizeof(Complex)) == 0;
    w.put(static_cast<std::uint8_t>(same));
    if (!same) {
      w.put_complex(job.p_start, m);
      w.put_complex(job.p_target, m);
    }
    w.put(job.gamma);
    w.put_complex(job.x, n);
  }
  const int tag = messages::kWorkerTag + s.worker;
  messages::send(w.bytes(), s.rank, tag);
  const std::vector<char> bytes = messages::receive(s.rank, tag);
  messages::Reader in(bytes);
  if (in.get<std::int32_t>() == 0)
    throw std::runtime_error("MPI rank " + std::to_string(s.rank) + " failed a batch: " + in.get_string());
  const auto returned = in.get<std::uint64_t>();
  if (returned != count)
    throw std::runtime_error("MPI rank " + std::to_string(s.rank) + " returned " + std::to_string(returned) +
                             " results for " + std::to_string(count) + " paths");
  for (std::size_t k = 0; k < count; ++k) out[k] = messages::get_result(in);
  paths_tracked_ += count;
}

}  // namespace sixbar::parallel
