#pragma once
// A group of threads that is safe to leave by an exception. A std::thread destroyed while joinable calls
// std::terminate, which is how a failed thread start (std::system_error, when the machine has no room for
// another stack) once aborted a run in the middle of starting its pool (docs/robustness.md, "Threads").
// Here a failed start asks the started threads to stop, joins them and throws a std::system_error that
// says how many threads were asked for.
#include <algorithm>
#include <functional>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace sixbar::concurrency {

class ThreadGroup {
 public:
  // `stop` makes the started threads return soon (sets their stop flag and wakes them); it is called only
  // when the group is left by an exception.
  ThreadGroup(int planned, std::function<void()> stop) : planned_(planned), stop_(std::move(stop)) {
    threads_.reserve(static_cast<std::size_t>(std::max(planned, 0)));
  }
  ~ThreadGroup() {
    if (threads_.empty()) return;
    if (stop_) stop_();
    join();
  }
  ThreadGroup(const ThreadGroup&) = delete;
  ThreadGroup& operator=(const ThreadGroup&) = delete;

  template <class F>
  void start(F&& f) {
    try {
      threads_.emplace_back(std::forward<F>(f));
    } catch (const std::system_error& e) {
      throw std::system_error(e.code(), "cannot start thread " + std::to_string(threads_.size() + 1) + " of " +
                                            std::to_string(planned_) + " (ask for fewer with --threads)");
    }
  }
  // Waits for every started thread; the group is empty afterwards.
  void join() {
    for (auto& t : threads_)
      if (t.joinable()) t.join();
    threads_.clear();
  }
  std::size_t size() const { return threads_.size(); }

 private:
  int planned_;
  std::function<void()> stop_;
  std::vector<std::thread> threads_;
};

}  // namespace sixbar::concurrency
