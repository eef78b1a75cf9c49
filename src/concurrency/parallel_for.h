#pragma once
// A parallel for over indices: [0, count) cut into chunks of `grain` that the workers claim in turn, so
// uneven items spread themselves. Each index is visited once, by one thread; a body that writes only its
// own items gives the same result on any thread count.
#include <algorithm>
#include <atomic>
#include <cstddef>

#include "concurrency/run_workers.h"

namespace sixbar::concurrency {

// Calls body(first, last) on chunks that cover [0, count), on at most `workers` threads (the caller one
// of them) and never more than there are chunks. An exception in a body stops the claims and is rethrown.
template <class Body>
void parallel_for(std::size_t count, int workers, std::size_t grain, Body&& body) {
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t chunks = (count + grain - 1) / grain;
  const int threads = static_cast<int>(std::clamp<std::size_t>(chunks, 1, static_cast<std::size_t>(std::max(workers, 1))));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  run_workers(
      threads,
      [&](int) {
        for (std::size_t c = next++; c < chunks && !stop; c = next++)
          body(c * grain, std::min(count, (c + 1) * grain));
      },
      [&] { stop = true; });
}

}  // namespace sixbar::concurrency
