// Total-degree solves of katsura-10 (1024 paths, 1024 solutions) and cyclic-7 (5040 paths, 924 solutions)
// on 2 threads, with the C++ systems of tests/homotopy/test_systems.h. Counters: paths/s, the distinct
// nonsingular solutions found, and the failed paths. The targets (issue 3): katsura-10 under 0.25 s,
// cyclic-7 under 1 s, nothing missed.
#include <benchmark/benchmark.h>

#include "homotopy/solve.h"
#include "test_systems.h"

namespace sixbar::homotopy {
namespace {

void run_solve(benchmark::State& state, const System& f) {
  SolveOptions options;
  options.threads = static_cast<int>(state.range(0));
  SolveSummary s;
  for (auto _ : state) {
    s = solve_total_degree(f, {}, options, {});
    benchmark::DoNotOptimize(s);
  }
  state.counters["paths/s"] =
      benchmark::Counter(static_cast<double>(s.paths * state.iterations()), benchmark::Counter::kIsRate);
  state.counters["solutions"] = static_cast<double>(s.nonsingular_finite);
  state.counters["failed"] = static_cast<double>(s.failed);
  state.counters["singular"] = static_cast<double>(s.singular);
  state.counters["at_infinity"] = static_cast<double>(s.at_infinity);
  state.counters["dd_paths"] = static_cast<double>(s.double_double);
}

void BM_Katsura10(benchmark::State& state) { run_solve(state, testing::Katsura(10)); }
void BM_Cyclic7(benchmark::State& state) { run_solve(state, testing::Cyclic(7)); }

BENCHMARK(BM_Katsura10)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Cyclic7)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sixbar::homotopy

BENCHMARK_MAIN();
