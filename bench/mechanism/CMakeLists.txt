# ns per fused evaluation of the Stephenson II system; position analysis and full crank turn.
add_executable(bench_mechanism mechanism_bench.cc)
target_link_libraries(bench_mechanism PRIVATE sixbar_mechanism benchmark::benchmark benchmark::benchmark_main)
sixbar_configure_target(bench_mechanism)
