// concurrency::ThreadGroup: a group left by an exception stops and joins its threads instead of calling
// std::terminate (a std::thread destroyed while joinable), which is how a failed thread start aborted
// `sixbar generic --threads 100000` (docs/robustness.md, "Threads").
#include "concurrency/thread_group.h"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <fstream>
#include <stdexcept>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace sixbar::concurrency {
namespace {

TEST(ThreadGroup, AnExceptionWhileWorkersRunStopsAndJoinsThem) {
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
        ThreadGroup pool(3, [&] {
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

TEST(ThreadGroup, JoinWaitsForEveryWorkerAndStopIsNotCalled) {
  std::atomic<int> done{0};
  bool stopped = false;
  ThreadGroup pool(4, [&] { stopped = true; });
  for (int i = 0; i < 4; ++i) pool.start([&] { ++done; });
  EXPECT_EQ(pool.size(), 4u);
  pool.join();
  EXPECT_EQ(done.load(), 4);
  EXPECT_EQ(pool.size(), 0u);
  EXPECT_FALSE(stopped);
}

// Under an address-space limit that leaves room for a few 8 MiB thread stacks only, starting a hundred
// threads fails with the std::system_error that names the count, and the started ones are joined. In a
// child process, so that the limit stays there.
TEST(ThreadGroup, AFailedStartThrowsASystemErrorThatNamesTheCount) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit allows";
#endif
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    long pages = 0;
    std::ifstream("/proc/self/statm") >> pages;
    const rlim_t limit = static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + (40u << 20);
    const rlimit r{limit, limit};
    if (setrlimit(RLIMIT_AS, &r) != 0) _exit(3);
    std::atomic<bool> stop{false};
    try {
      ThreadGroup group(100, [&] { stop = true; });
      for (int i = 0; i < 100; ++i)
        group.start([&] {
          while (!stop) std::this_thread::yield();
        });
    } catch (const std::system_error& e) {
      _exit(std::string(e.what()).find(" of 100 ") != std::string::npos ? 0 : 2);
    }
    _exit(1);  // every thread started: the limit tested nothing
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: all started, 2: the message does not name the count, 3: no limit";
}

}  // namespace
}  // namespace sixbar::concurrency
