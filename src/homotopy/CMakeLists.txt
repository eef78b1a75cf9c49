sixbar_library(homotopy
  SOURCES double_double.cc
          path_result.cc linear_solver.cc homotopy.cc parameter_homotopy.cc total_degree.cc
          tracker.cc solve.cc
  DEPS Eigen3::Eigen Threads::Threads)
