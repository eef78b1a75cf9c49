# Monodromy paths of the Stephenson II system: steps, evaluations and CPU time per path (a plain driver).
add_executable(monodromy_path_bench monodromy_path_bench.cc)
target_link_libraries(monodromy_path_bench PRIVATE sixbar_synthesis sixbar_mechanism sixbar_homotopy)
sixbar_configure_target(monodromy_path_bench)

# Synthesis from a generic set on planted tasks: path counts, seconds and planted linkages found per case.
add_executable(planted_synthesis_bench planted_synthesis_bench.cc)
target_link_libraries(planted_synthesis_bench PRIVATE sixbar_synthesis sixbar_mechanism sixbar_homotopy sixbar_test_support sixbar_io)
sixbar_configure_target(planted_synthesis_bench)

# Synthesis of planted cases read from a file (any planting), with misses followed back to their paths.
add_executable(planted_case_bench planted_case_bench.cc)
target_link_libraries(planted_case_bench PRIVATE sixbar_test_support sixbar_synthesis sixbar_mechanism sixbar_homotopy sixbar_io)
sixbar_configure_target(planted_case_bench)

# Badly conditioned planted cases (random linkages of a wider box, conditions 1e11-1e13) for the above.
add_executable(hard_cases hard_cases.cc)
target_link_libraries(hard_cases PRIVATE sixbar_mechanism nlohmann_json::nlohmann_json Eigen3::Eigen)
sixbar_configure_target(hard_cases)
sixbar_eigen_sources(hard_cases.cc)

# Monodromy of the Stephenson II system with the local workers in lock-step and one path at a time.
add_executable(monodromy_lockstep_bench monodromy_lockstep_bench.cc)
target_link_libraries(monodromy_lockstep_bench PRIVATE sixbar_synthesis sixbar_mechanism sixbar_homotopy)
sixbar_configure_target(monodromy_lockstep_bench)
