#pragma once
// Fork-join of a fixed number of workers, the calling thread one of them: what every parallel part of the
// program is built on (the ordered pipeline, the parallel for, the monodromy's workers).
#include <exception>
#include <functional>
#include <mutex>

#include "concurrency/thread_group.h"

namespace sixbar::concurrency {

// Runs body(w) for w = 0 .. workers - 1, body(0) on the calling thread and the others on threads started
// in that order, and returns once all have returned. The first exception that leaves a body calls stop()
// (which must make the other bodies return soon) and is rethrown after all have returned; a failed thread
// start throws ThreadGroup's std::system_error before body(0) runs.
inline void run_workers(int workers, const std::function<void(int worker)>& body, const std::function<void()>& stop) {
  std::mutex mutex;
  std::exception_ptr error;
  auto guarded = [&](int w) {
    try {
      body(w);
    } catch (...) {
      {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
      }
      if (stop) stop();
    }
  };
  {
    ThreadGroup threads(workers - 1, stop);
    for (int w = 1; w < workers; ++w) threads.start([&guarded, w] { guarded(w); });
    guarded(0);
    threads.join();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace sixbar::concurrency
