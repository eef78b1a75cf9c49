#include "homotopy/monodromy_queue.h"

namespace sixbar::homotopy {

void MonodromyQueue::push(MonodromyTask task, Place place) {
  std::lock_guard lock(mutex_);
  switch (place) {
    case Place::front: tasks_.push_front(std::move(task)); break;
    case Place::back: tasks_.push_back(std::move(task)); break;
    case Place::retry:
      retry_tasks_.push_back(std::move(task));
      work_ready_.notify_all();
      return;
  }
  work_ready_.notify_one();
}

std::optional<MonodromyTask> MonodromyQueue::take() {
  std::unique_lock lock(mutex_);
  for (;;) {
    work_ready_.wait(lock, [&] { return stop_ || !tasks_.empty() || !retry_tasks_.empty(); });
    if (stop_) return std::nullopt;
    std::deque<MonodromyTask>& queue = retry_tasks_.empty() ? tasks_ : retry_tasks_;
    MonodromyTask task = std::move(queue.front());
    queue.pop_front();
    if (task.already_carried()) {
      ++skipped_;
      if (tasks_.empty() && in_flight_ == 0) result_ready_.notify_one();  // the coordinator may be idle
      continue;
    }
    ++in_flight_;
    return task;
  }
}

std::optional<MonodromyTask> MonodromyQueue::take_on_arc(const Complex* p_from, const Complex* p_to, Complex gamma) {
  std::lock_guard lock(mutex_);
  if (stop_) return std::nullopt;
  std::size_t seen = 0;
  for (auto it = tasks_.begin(); it != tasks_.end() && seen < kArcWindow; ++seen) {
    if (it->p_from != p_from || it->p_to != p_to || it->gamma != gamma) {
      ++it;
      continue;
    }
    if (it->already_carried()) {
      it = skip(it);
      continue;
    }
    MonodromyTask task = std::move(*it);
    tasks_.erase(it);
    ++in_flight_;
    return task;
  }
  return std::nullopt;
}

std::deque<MonodromyTask>::iterator MonodromyQueue::skip(std::deque<MonodromyTask>::iterator it) {
  ++skipped_;
  it = tasks_.erase(it);
  if (tasks_.empty() && in_flight_ == 0) result_ready_.notify_one();  // the coordinator may be idle
  return it;
}

bool MonodromyQueue::take_batch(std::size_t size, std::vector<MonodromyTask>& batch) {
  batch.clear();
  std::unique_lock lock(mutex_);
  work_ready_.wait(lock, [&] { return stop_ || !tasks_.empty(); });
  if (stop_) return false;
  while (!tasks_.empty() && batch.size() < size) {
    MonodromyTask task = std::move(tasks_.front());
    tasks_.pop_front();
    if (task.already_carried()) {
      ++skipped_;
      continue;
    }
    batch.push_back(std::move(task));
  }
  if (batch.empty()) result_ready_.notify_one();
  in_flight_ += batch.size();
  return true;
}

void MonodromyQueue::give_back(std::vector<MonodromyTask>& batch) {
  {
    std::lock_guard lock(mutex_);
    in_flight_ -= batch.size();
    for (auto& task : batch) tasks_.push_front(std::move(task));
  }
  work_ready_.notify_all();
}

void MonodromyQueue::finish(MonodromyOutcome outcome) {
  {
    std::lock_guard lock(mutex_);
    --in_flight_;
    outcomes_.push_back(std::move(outcome));
  }
  result_ready_.notify_one();
}

void MonodromyQueue::finish(std::vector<MonodromyOutcome>& outcomes) {
  {
    std::lock_guard lock(mutex_);
    in_flight_ -= outcomes.size();
    for (auto& outcome : outcomes) outcomes_.push_back(std::move(outcome));
  }
  result_ready_.notify_one();
}

std::deque<MonodromyOutcome> MonodromyQueue::outcomes(std::chrono::milliseconds wait) {
  std::deque<MonodromyOutcome> batch;
  std::unique_lock lock(mutex_);
  result_ready_.wait_for(lock, wait, [&] { return !outcomes_.empty(); });
  batch.swap(outcomes_);
  return batch;
}

bool MonodromyQueue::idle() {
  std::lock_guard lock(mutex_);
  return tasks_.empty() && retry_tasks_.empty() && in_flight_ == 0 && outcomes_.empty();
}

std::size_t MonodromyQueue::pending() {
  std::lock_guard lock(mutex_);
  return tasks_.size();
}

void MonodromyQueue::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  work_ready_.notify_all();
}

bool MonodromyQueue::stopped() {
  std::lock_guard lock(mutex_);
  return stop_;
}

}  // namespace sixbar::homotopy
