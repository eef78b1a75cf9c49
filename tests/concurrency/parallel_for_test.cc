// concurrency::parallel_for: every index once, by one thread, whatever the thread count and grain; an
// exception in a body reaches the caller.
#include "concurrency/parallel_for.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace sixbar::concurrency {
namespace {

TEST(ParallelFor, VisitsEveryIndexOnceOnAnyThreadCountAndGrain) {
  for (int workers : {1, 2, 3, 8})
    for (std::size_t grain : {1u, 7u, 256u})
      for (std::size_t count : {0u, 1u, 5u, 1000u}) {
        std::vector<std::atomic<int>> visits(count);
        parallel_for(count, workers, grain, [&](std::size_t first, std::size_t last) {
          EXPECT_LE(last - first, grain);
          for (std::size_t i = first; i < last; ++i) ++visits[i];
        });
        for (std::size_t i = 0; i < count; ++i)
          ASSERT_EQ(visits[i].load(), 1) << "index " << i << " of " << count << ", " << workers << " workers, grain " << grain;
      }
}

TEST(ParallelFor, RunsOnSeveralThreadsWhenThereAreChunksForThem) {
  std::mutex mutex;
  std::set<std::thread::id> threads;
  std::atomic<int> waiting{0};
  // Each of the two chunks waits until the other has started: only two threads can finish this.
  parallel_for(2, 2, 1, [&](std::size_t, std::size_t) {
    {
      std::lock_guard lock(mutex);
      threads.insert(std::this_thread::get_id());
    }
    ++waiting;
    while (waiting < 2) std::this_thread::yield();
  });
  EXPECT_EQ(threads.size(), 2u);
}

TEST(ParallelFor, AnExceptionInABodyReachesTheCallerAndStopsTheClaims) {
  std::atomic<std::size_t> visited{0};
  // Each chunk takes at least 100 us, so the other thread would need half a second to claim them all: far
  // longer than a throw takes to reach the stop, even on a loaded machine (empty bodies made this a race).
  EXPECT_THROW(parallel_for(10000, 2, 1,
                            [&](std::size_t first, std::size_t) {
                              ++visited;
                              if (first == 10) throw std::runtime_error("chunk 10 failed");
                              std::this_thread::sleep_for(std::chrono::microseconds(100));
                            }),
               std::runtime_error);
  EXPECT_LT(visited.load(), 10000u);
}

}  // namespace
}  // namespace sixbar::concurrency
