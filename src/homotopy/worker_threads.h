#pragma once
// A pool of worker threads that is safe to leave by an exception. A std::thread destroyed while joinable
// calls std::terminate, which is how a failed thread start (std::system_error, when the machine has no
// room for another stack) used to abort a run in the middle of starting its pool (issue 26). Here a
// failed start asks the started workers to stop, joins them and throws a std::system_error that says how
// many threads were asked for.
#include <functional>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace sixbar::homotopy {

class WorkerThreads {
 public:
  // `stop` makes the started workers return soon (sets their stop flag and wakes them); it is called
  // only when the pool is left by an exception.
  WorkerThreads(int planned, std::function<void()> stop) : planned_(planned), stop_(std::move(stop)) {
    threads_.reserve(static_cast<std::size_t>(std::max(planned, 0)));
  }
  ~WorkerThreads() {
    if (threads_.empty()) return;
    if (stop_) stop_();
    join();
  }
  WorkerThreads(const WorkerThreads&) = delete;
  WorkerThreads& operator=(const WorkerThreads&) = delete;

  template <class F>
  void start(F&& f) {
    try {
      threads_.emplace_back(std::forward<F>(f));
    } catch (const std::system_error& e) {
      throw std::system_error(e.code(), "cannot start thread " + std::to_string(threads_.size() + 1) + " of " +
                                            std::to_string(planned_) + " (ask for fewer with --threads)");
    }
  }
  // Waits for every started worker; the pool is empty afterwards.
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

}  // namespace sixbar::homotopy
