# Candidates analysed per second (a plain driver; docs/candidates.md, "Measured").
add_executable(candidates_bench candidates_bench.cc)
target_link_libraries(candidates_bench PRIVATE sixbar_candidates sixbar_io sixbar_test_support)
sixbar_configure_target(candidates_bench)
