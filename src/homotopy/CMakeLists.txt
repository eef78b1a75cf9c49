sixbar_library(homotopy
  SOURCES double_double.cc
          path_result.cc linear_solver.cc batch_lu.cc homotopy.cc parameter_homotopy.cc total_degree.cc
          projective_total_degree.cc scaling.cc tracker_options.cc tracker.cc lane_group.cc lockstep_tracker.cc solve.cc
          system.cc expression.cc expanded_polynomial.cc straight_line_program.cc polynomial_system.cc bertini_parser.cc
          monodromy.cc monodromy_graph.cc monodromy_queue.cc monodromy_workers.cc monodromy_checkpoint.cc
          capture_recapture.cc set_file.cc solution_store.cc distinct_endpoints.cc deflated_newton.cc
  DEPS sixbar_concurrency sixbar_io_base Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json Boost::context)
sixbar_eigen_sources(scaling.cc)
