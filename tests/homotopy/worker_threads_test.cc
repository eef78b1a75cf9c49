// homotopy::WorkerThreads: a pool left by an exception stops and joins its workers instead of calling
// std::terminate (a std::thread destroyed while joinable), which is how a failed thread start aborted
// `sixbar generic --threads 100000` (issue 26).
#include "homotopy/worker_threads.h"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <stdexcept>

#include <gtest/gtest.h>

namespace sixbar::homotopy {
namespace {

TEST(WorkerThreads, AnExceptionWhileWorkersRunStopsAndJoinsThem) {
  std::mutex mutex;
  std::condition_variable wake;
  bool stop = false;
  std::atomic<int> returned{0};
  auto worker = [&] {
    std::unique_lock lock(mutex);
    wake.wait(lock, [&] { return stop; });  // would wait forever without the stop
    ++returned;
  };
  EXPECT_THROW(
      {
        WorkerThreads pool(3, [&] {
          std::lock_guard lock(mutex);
          stop = true;
          wake.notify_all();
        });
        for (int i = 0; i < 3; ++i) pool.start(worker);
        throw std::runtime_error("the owner failed while its workers ran");
      },
      std::runtime_error);
  EXPECT_EQ(returned.load(), 3);
}

TEST(WorkerThreads, JoinWaitsForEveryWorkerAndStopIsNotCalled) {
  std::atomic<int> done{0};
  bool stopped = false;
  WorkerThreads pool(4, [&] { stopped = true; });
  for (int i = 0; i < 4; ++i) pool.start([&] { ++done; });
  EXPECT_EQ(pool.size(), 4u);
  pool.join();
  EXPECT_EQ(done.load(), 4);
  EXPECT_EQ(pool.size(), 0u);
  EXPECT_FALSE(stopped);
}

}  // namespace
}  // namespace sixbar::homotopy
