# Paths per second of the tracker on the C++ test systems of tests/homotopy (docs/homotopy.md).
add_executable(tracker_bench tracker_bench.cc)
target_include_directories(tracker_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/homotopy)
target_link_libraries(tracker_bench PRIVATE sixbar_homotopy benchmark::benchmark)
sixbar_configure_target(tracker_bench)
