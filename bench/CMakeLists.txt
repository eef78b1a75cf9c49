# Benchmarks (Google Benchmark and side-by-side drivers). Results are recorded in docs/benchmarks.md.
find_package(benchmark QUIET)
