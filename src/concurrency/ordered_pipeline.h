#pragma once
// An ordered pipeline over items 0 .. count - 1: a serial in-order input (workers claim the next indices),
// parallel work (on whatever threads claim them), and a serial in-order sink (items reach it in index
// order, one at a time) through a bounded reorder window (the live tokens: a worker may claim index i
// only once i < emitted + window). So a stream of any length runs in bounded memory, and what the sink
// sees does not depend on the thread count. The workers are the caller's (run_workers): they may claim
// one index or a batch, block for the window or only try (a thread that runs several items side by side
// must not block while one of its own items holds the window back).
#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace sixbar::concurrency {

struct IndexRange {
  std::size_t first = 0, last = 0;
  bool empty() const { return first == last; }
  std::size_t size() const { return last - first; }
};

template <class T>
class OrderedPipeline {
 public:
  using Sink = std::function<void(T&)>;
  OrderedPipeline(std::size_t count, std::size_t window, Sink sink)
      : count_(count), window_(std::max<std::size_t>(window, 1)), ring_(window_), sink_(std::move(sink)) {}

  // The next up to `batch` indices; waits while the window is full. Empty once all are claimed or stopped.
  IndexRange claim(std::size_t batch) {
    std::unique_lock lock(mutex_);
    window_free_.wait(lock, [&] { return claimable(); });
    return claim_locked(batch);
  }
  // As claim, without waiting: nullopt while the window is full.
  std::optional<IndexRange> try_claim(std::size_t batch) {
    std::lock_guard lock(mutex_);
    if (!claimable()) return std::nullopt;
    return claim_locked(batch);
  }
  // Waits until claim would not wait.
  void wait_for_window() {
    std::unique_lock lock(mutex_);
    window_free_.wait(lock, [&] { return claimable(); });
  }
  // Hands in the items of indices first .. first + items.size() - 1 (all claimed by the caller); the
  // thread that hands in the oldest missing item feeds the sink with what is then ready, in order.
  void deliver(std::size_t first, std::span<T> items) {
    std::unique_lock lock(mutex_);
    for (std::size_t k = 0; k < items.size(); ++k) ring_[(first + k) % window_] = std::move(items[k]);
    if (!emitting_ && first == next_emit_) {
      emitting_ = true;
      emit_ready(lock);
      emitting_ = false;
    }
  }
  // Records the exception being handled (the first one wins) and stops the claims.
  void fail() {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::current_exception();
    stop_locked();
  }
  // Stops the claims and wakes the waiting workers.
  void stop() {
    std::lock_guard lock(mutex_);
    stop_locked();
  }
  // Once every worker has returned: feeds the sink what is left and rethrows the first failure.
  void finish() {
    if (error_) std::rethrow_exception(error_);
    {  // an item handed in while another thread was feeding the sink may still wait in the ring
      std::unique_lock lock(mutex_);
      emit_ready(lock);
    }
    if (error_) std::rethrow_exception(error_);
  }

 private:
  bool claimable() const { return stop_ || next_claim_ >= count_ || next_claim_ < next_emit_ + window_; }
  IndexRange claim_locked(std::size_t batch) {
    if (stop_ || next_claim_ >= count_) return {};
    const std::size_t first = next_claim_;
    next_claim_ = std::min({count_, first + batch, next_emit_ + window_});
    return {first, next_claim_};
  }
  void stop_locked() {
    stop_ = true;
    window_free_.notify_all();
  }
  // Called with the lock held by the thread that owns `emitting_`; releases it around the sink.
  void emit_ready(std::unique_lock<std::mutex>& lock) {
    while (next_emit_ < count_ && ring_[next_emit_ % window_]) {
      T item = std::move(*ring_[next_emit_ % window_]);
      ring_[next_emit_ % window_].reset();
      ++next_emit_;
      window_free_.notify_all();
      lock.unlock();
      try {
        sink_(item);
      } catch (...) {
        lock.lock();
        if (!error_) error_ = std::current_exception();
        stop_locked();
        return;
      }
      lock.lock();
    }
  }

  std::size_t count_, window_;
  std::vector<std::optional<T>> ring_;
  Sink sink_;
  std::mutex mutex_;
  std::condition_variable window_free_;
  std::size_t next_claim_ = 0, next_emit_ = 0;
  bool emitting_ = false, stop_ = false;
  std::exception_ptr error_;
};

}  // namespace sixbar::concurrency
