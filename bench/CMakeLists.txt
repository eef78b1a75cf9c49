# Benchmarks (Google Benchmark and side-by-side drivers). Results are recorded in docs/benchmarks.md.
find_package(benchmark QUIET)
add_subdirectory(homotopy_vs_phcpack)
if(benchmark_FOUND)
  add_subdirectory(mechanism)
endif()
