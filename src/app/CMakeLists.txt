# The `sixbar` executable. Each subcommand is one *_command.cc file that registers itself (command.h).
add_executable(sixbar
  main.cc
  flag_checks.cc
  command.cc
  fit_command.cc
  solve_system_command.cc
  duration.cc
  generic_command.cc
  synthesize_command.cc
  analyze_command.cc
  verify_command.cc
  mpi_context.cc
  progress_line.cc
  tasks_command.cc
  candidates_command.cc
  candidate_figures.cc
  generator_command.cc
  sweep_files.cc
  device_files.cc
  monodromy_progress.cc
  synthesis_set.cc
  design_report.cc
  design_pipeline.cc
  design_command.cc
  device_command.cc
  simulate_command.cc
)
# Its own headers as "app/x.h"; the libraries' headers come with linking them (README.md, "Layout").
sixbar_include_root(${PROJECT_BINARY_DIR}/include/app app)
target_include_directories(sixbar PRIVATE ${PROJECT_BINARY_DIR}/include/app)
target_link_libraries(sixbar PRIVATE CLI11::CLI11 sixbar_io sixbar_trajectory sixbar_kinematics sixbar_homotopy sixbar_synthesis sixbar_candidates sixbar_mechanism sixbar_parallel sixbar_device sixbar_device_io sixbar_report)
target_compile_definitions(sixbar PRIVATE
  SIXBAR_VERSION="${PROJECT_VERSION}" SIXBAR_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
sixbar_configure_target(sixbar)
set_target_properties(sixbar PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
