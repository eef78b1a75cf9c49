#pragma once
// The work between a monodromy run's coordinator and its path workers (docs/generic-set.md): tasks (a
// solution to carry along an arc) in, outcomes (where it arrived) out. The coordinator alone reads the
// graph and decides; the workers only track. Probe and verification tasks go to the front: they measure
// the set as it is now, however long the main queue.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <vector>

#include "homotopy/system.h"

namespace sixbar::homotopy {

constexpr int kProbeEdge = -1;  // MonodromyTask::edge of a probe: a fresh start pair tracked to the base

struct MonodromyTask {
  int edge;
  int from;              // node the path starts at
  std::size_t solution;  // index at `from`, main-graph tasks only (for the done flags)
  std::vector<Complex> x;
  const std::atomic<std::uint8_t>* done = nullptr;  // main-edge tasks: the start's done flags and this slot's bit
  std::uint8_t bit = 0;
  bool retry = false;  // a main-edge path that failed once, tracked again with the retry tracker
  // The arc, filled in on the coordinating thread: workers never index the node and edge deques, which
  // that thread appends to while they run.
  const Complex* p_from = nullptr;
  const Complex* p_to = nullptr;
  Complex gamma = 1.0;
  // True when an arrival along this task's slot carried it meanwhile (the path would find nothing new).
  bool already_carried() const { return done && (done->load(std::memory_order_relaxed) & bit); }
};

struct MonodromyOutcome {
  MonodromyTask task;
  bool ok;  // a finite, well-conditioned endpoint
  std::vector<Complex> x;
};

class MonodromyQueue {
 public:
  enum class Place { front, back, retry };
  void push(MonodromyTask task, Place place);

  // A local worker's next task (retries first), waiting for one; nullopt once stopped.
  std::optional<MonodromyTask> take();
  // Without waiting: a queued main task (not a retry) on the arc (p_from, p_to, gamma), among the first
  // kArcWindow, for a lane beside paths of that arc; nullopt if none (or stopped).
  std::optional<MonodromyTask> take_on_arc(const Complex* p_from, const Complex* p_to, Complex gamma);
  static constexpr std::size_t kArcWindow = 64;
  // A remote slot's next batch of up to `size` tasks (no retries: those are for the careful local tracker),
  // waiting for one; false once stopped. An empty batch (every task already carried) is possible.
  bool take_batch(std::size_t size, std::vector<MonodromyTask>& batch);
  // Tasks that could not be tracked (a remote slot that failed) go back to the front.
  void give_back(std::vector<MonodromyTask>& batch);
  void finish(MonodromyOutcome outcome);
  void finish(std::vector<MonodromyOutcome>& outcomes);

  // The coordinator's side: the outcomes so far, waiting up to `wait` for one.
  std::deque<MonodromyOutcome> outcomes(std::chrono::milliseconds wait);
  // No task queued or in flight and no outcome waiting.
  bool idle();
  std::size_t pending();
  std::size_t skipped() const { return skipped_.load(); }
  // Wakes every worker and makes take() return nullopt.
  void stop();
  bool stopped();

 private:
  std::mutex mutex_;
  std::condition_variable work_ready_, result_ready_;
  std::deque<MonodromyTask> tasks_;
  std::deque<MonodromyTask> retry_tasks_;  // local threads only (their tracker options differ)
  std::deque<MonodromyOutcome> outcomes_;
  std::size_t in_flight_ = 0;
  // Drops the task at `it` as carried (already_carried), waking the coordinator if nothing is left.
  std::deque<MonodromyTask>::iterator skip(std::deque<MonodromyTask>::iterator it);
  bool stop_ = false;
  std::atomic<std::size_t> skipped_ = 0;  // queued tasks whose slot an arrival carried first
};

}  // namespace sixbar::homotopy
