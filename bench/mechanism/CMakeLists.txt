# ns per fused evaluation of the Stephenson II system; position analysis and full crank turn.
add_executable(bench_mechanism mechanism_bench.cc)
target_link_libraries(bench_mechanism PRIVATE sixbar_mechanism sixbar_test_support benchmark::benchmark benchmark::benchmark_main)
sixbar_configure_target(bench_mechanism)
# Eliminated against uneliminated formulation on identical parameter homotopies (a plain driver).
add_executable(formulation_bench formulation_bench.cc)
target_link_libraries(formulation_bench PRIVATE sixbar_mechanism sixbar_test_support)
sixbar_configure_target(formulation_bench)
# Analyses per second over planted linkages with tasks and a target: reference against tracked crank turn.
add_executable(analysis_throughput_bench analysis_throughput_bench.cc)
target_link_libraries(analysis_throughput_bench PRIVATE sixbar_mechanism sixbar_test_support)
sixbar_configure_target(analysis_throughput_bench)
# Condition numbers of the same exact solutions in the eliminated and the uneliminated form (a plain driver).
add_executable(formulation_condition_bench formulation_condition_bench.cc)
target_link_libraries(formulation_condition_bench PRIVATE sixbar_mechanism sixbar_synthesis sixbar_test_support nlohmann_json::nlohmann_json)
sixbar_configure_target(formulation_condition_bench)
