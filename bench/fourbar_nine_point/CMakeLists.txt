# The nine-point four-bar problem solved by monodromy and checked (a plain driver; docs/benchmarks.md).
add_executable(nine_point_bench nine_point_bench.cc)
target_link_libraries(nine_point_bench PRIVATE sixbar_test_support)
sixbar_configure_target(nine_point_bench)
