// Monodromy with and without lock-step (MonodromyOptions::lockstep): the same run of the Stephenson II
// system (the complete set, or with --task-space the task-space set computed directly), up to K orbits
// or saturation, once with the local workers four paths an arc at a time and once one path at a time.
// Prints each run's orbits, paths, wall seconds and CPU seconds of the process, and CPU microseconds a
// path, which a machine shared with other work inflates less than wall time.
// Usage: monodromy_lockstep_bench [--orbits K] [--threads T] [--seed S] [--task-space] [--only on|off]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "synthesis/generic_set.h"
#include "synthesis/task_space_set.h"

namespace {

double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

struct Args {
  std::size_t orbits = 20000;  // 0: to saturation
  int threads = 2;
  std::uint64_t seed = 1;
  bool task_space = false;
  std::string only;  // "on", "off" or both
};

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--orbits") && has_value) a.orbits = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--threads") && has_value) a.threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--seed") && has_value) a.seed = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--only") && has_value) a.only = argv[++i];
    else if (!std::strcmp(argv[i], "--task-space")) a.task_space = true;
    else return false;
  }
  return a.only.empty() || a.only == "on" || a.only == "off";
}

void run(const Args& a, bool lockstep) {
  sixbar::synthesis::GenericSetOptions options;
  options.threads = a.threads;
  options.seed = a.seed;
  options.target_orbits = a.orbits;
  options.lockstep = lockstep;
  const double cpu0 = process_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  const sixbar::synthesis::GenericSet set =
      a.task_space ? sixbar::synthesis::compute_task_space_set(options) : sixbar::synthesis::compute_generic_set(options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = process_cpu_seconds() - cpu0;
  const std::size_t paths = set.statistics.monodromy ? set.statistics.monodromy->paths_tracked : 0;
  std::printf("lockstep %-3s  %8zu orbits (%s)  %9zu paths  %8.1f s wall  %8.1f s CPU  %7.1f us CPU a path\n",
              lockstep ? "on" : "off", set.orbits(), to_string(set.status), paths, wall, cpu,
              paths ? 1e6 * cpu / static_cast<double>(paths) : 0.0);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) {
    std::fprintf(stderr, "usage: %s [--orbits K] [--threads T] [--seed S] [--task-space] [--only on|off]\n", argv[0]);
    return 2;
  }
  std::printf("%s set, %zu orbits at most (0: saturation), %d threads, seed %llu\n",
              a.task_space ? "task-space" : "complete", a.orbits, a.threads, static_cast<unsigned long long>(a.seed));
  if (a.only != "off") run(a, true);
  if (a.only != "on") run(a, false);
  return 0;
}
