# Candidates analysed per second (a plain driver; docs/candidates.md, "Measured").
add_executable(candidates_bench candidates_bench.cc)
target_link_libraries(candidates_bench PRIVATE sixbar_candidates sixbar_io sixbar_test_support)
sixbar_configure_target(candidates_bench)

# Refinement of chosen generators read from generator.json files (docs/candidates.md, "Refinement").
add_executable(refinement_bench refinement_bench.cc)
target_link_libraries(refinement_bench PRIVATE sixbar_candidates sixbar_device_io)
sixbar_configure_target(refinement_bench)
