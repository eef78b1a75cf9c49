#include "parallel/serve_remote_tracking.h"

#include <array>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <system_error>
#include <thread>

#include "homotopy/lockstep_tracker.h"
#include "homotopy/parameter_homotopy.h"
#include "homotopy/tracker.h"
#include "parallel/messages.h"
#include "parallel/mpi_session.h"

namespace sixbar::parallel {
namespace {

using homotopy::Complex;

// One worker thread: its own homotopy and trackers, rebuilt only when the tracker options change.
class Worker {
 public:
  Worker(const homotopy::System& system, int index)
      : system_(system), tag_(messages::kWorkerTag + index),
        n_(static_cast<std::size_t>(system.num_variables())), m_(static_cast<std::size_t>(system.num_parameters())),
        p_start_(m_), p_target_(m_), x_(n_) {}

  void run() {
    for (;;) {
      const std::vector<char> bytes = messages::receive(0, tag_);
      messages::Reader in(bytes);
      if (in.get<messages::Batch>() == messages::Batch::shutdown) return;
      messages::Writer reply;
      try {
        std::vector<homotopy::PathResult> results = track(in);
        reply.put(std::int32_t{1});
        reply.put(static_cast<std::uint64_t>(results.size()));
        for (const auto& r : results) messages::put_result(reply, r);
      } catch (const std::exception& e) {
        reply = messages::Writer();
        reply.put(std::int32_t{0});
        reply.put_string(e.what());
      }
      messages::send(reply.bytes(), 0, tag_);
    }
  }

 private:
  std::vector<homotopy::PathResult> track(messages::Reader& in) {
    const auto count = in.get<std::uint64_t>();
    std::array<char, sizeof(homotopy::TrackerOptions)> options_bytes;
    in.get_bytes(options_bytes.data(), options_bytes.size());
    const bool lockstep = in.get<std::uint8_t>() != 0;
    if (!tracker_ || options_bytes != tracker_options_) {
      tracker_.reset();
      lockstep_.reset();
      std::memcpy(&options_, options_bytes.data(), sizeof options_);
      tracker_options_ = options_bytes;
    }
    std::vector<homotopy::PathResult> results(count);
    starts_.resize(count * n_);
    for (std::uint64_t k = 0; k < count; ++k) {
      if (in.get<std::uint8_t>() == 0) {
        if (lockstep && k > 0) throw std::runtime_error("a lock-step batch of more than one homotopy");
        in.get_complex(p_start_.data(), m_);
        in.get_complex(p_target_.data(), m_);
      } else if (k == 0) {
        throw std::runtime_error("batch starts without parameters");
      }
      const auto gamma = in.get<Complex>();
      if (lockstep && k > 0 && gamma != homotopy_->gamma())
        throw std::runtime_error("a lock-step batch of more than one homotopy");
      Complex* x = starts_.data() + k * n_;
      in.get_complex(x, n_);
      if (!homotopy_) {
        homotopy_ = std::make_unique<homotopy::ParameterHomotopy>(system_, p_start_, p_target_, gamma);
      } else if (!lockstep || k == 0) {
        homotopy_->set_parameters(p_start_.data(), p_target_.data(), gamma);
      }
      if (!tracker_) tracker_ = std::make_unique<homotopy::Tracker>(*homotopy_, options_);
      if (!lockstep) results[k] = tracker_->track(x, 1.0, 0.0);
    }
    if (lockstep) track_in_lockstep(results);
    return results;
  }

  // The batch's paths as track_paths tracks them with SolveOptions::lockstep, four at a time.
  void track_in_lockstep(std::vector<homotopy::PathResult>& results) {
    using homotopy::LockstepTracker;
    if (!lockstep_) lockstep_ = std::make_unique<LockstepTracker>(*homotopy_, options_);
    std::size_t next = 0;
    std::size_t path_of[LockstepTracker::kLanes] = {};
    LockstepTracker::Callbacks callbacks;
    callbacks.feed = [&](int lane, Complex* x) {
      if (next >= results.size()) return LockstepTracker::Feed::none;
      std::copy(starts_.data() + next * n_, starts_.data() + (next + 1) * n_, x);
      path_of[lane] = next++;
      return LockstepTracker::Feed::path;
    };
    callbacks.done = [&](int lane, const Complex* x, const LockstepTracker::Stop& stop) {
      const std::size_t k = path_of[lane];
      results[k] = homotopy::conclude_lockstep_path(*tracker_, x, stop, starts_.data() + k * n_);
    };
    callbacks.wait = [] {};
    lockstep_->run(callbacks);
  }

  const homotopy::System& system_;
  int tag_;
  std::size_t n_, m_;
  std::vector<Complex> p_start_, p_target_, x_;
  std::unique_ptr<homotopy::ParameterHomotopy> homotopy_;
  std::unique_ptr<homotopy::Tracker> tracker_;
  std::unique_ptr<homotopy::LockstepTracker> lockstep_;
  homotopy::TrackerOptions options_;
  std::array<char, sizeof(homotopy::TrackerOptions)> tracker_options_{};
  std::vector<Complex> starts_;
};

std::string describe(const std::vector<const homotopy::System*>& systems) {
  std::string s;
  for (const auto* system : systems)
    s += (s.empty() ? "" : ", ") + system->name() + " (" + std::to_string(system->num_variables()) + " variables, " +
         std::to_string(system->num_parameters()) + " parameters)";
  return s.empty() ? "no system" : s;
}

}  // namespace

bool serve_remote_tracking(const std::vector<const homotopy::System*>& systems, int threads) {
  for (;;) {
    const std::vector<char> bytes = messages::receive(0, messages::kControlTag);
    messages::Reader in(bytes);
    if (in.get<messages::Control>() == messages::Control::release) return false;
    const int asked_threads = in.get<std::int32_t>();
    const int n = in.get<std::int32_t>(), m = in.get<std::int32_t>();
    const std::string name = in.get_string();
    const homotopy::System* system = nullptr;
    for (const auto* s : systems)
      if (s->name() == name && s->num_variables() == n && s->num_parameters() == m) system = s;
    messages::Writer hello;
    if (!system) {
      hello.put(std::int32_t{0});
      hello.put(std::int32_t{0});
      hello.put_string("asked to serve " + name + " (" + std::to_string(n) + " variables, " + std::to_string(m) +
                       " parameters), serves " + describe(systems));
      messages::send(hello.bytes(), 0, messages::kHelloTag);
      continue;
    }
    // The workers block on MPI receives, so each is a thread of its own. They start before the hello:
    // a thread the machine cannot start is left out of the count rank 0 is told, not an abort.
    const int planned = rank_threads(threads > 0 ? threads : asked_threads);
    std::vector<std::jthread> pool;
    std::string start_error;
    for (int w = 0; w < planned; ++w) {
      try {
        pool.emplace_back([system, w] {
          Worker worker(*system, w);
          worker.run();
        });
      } catch (const std::system_error& e) {
        start_error = e.what();
        break;
      }
    }
    if (pool.empty()) {
      hello.put(std::int32_t{0});
      hello.put(std::int32_t{0});
      hello.put_string("cannot start any of " + std::to_string(planned) + " worker threads: " + start_error);
      messages::send(hello.bytes(), 0, messages::kHelloTag);
      continue;
    }
    hello.put(std::int32_t{1});
    hello.put(static_cast<std::int32_t>(pool.size()));
    hello.put_string(name);
    messages::send(hello.bytes(), 0, messages::kHelloTag);
    return true;  // the jthreads join here, once rank 0 has shut every worker down
  }
}

bool serve_remote_tracking(const homotopy::System& system, int threads) {
  return serve_remote_tracking(std::vector<const homotopy::System*>{&system}, threads);
}

}  // namespace sixbar::parallel
