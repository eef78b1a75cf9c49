# Tests of src/trajectory, one file per header.
sixbar_eigen_sources(fourier_least_squares_test.cc)
sixbar_test(trajectory_test
  SOURCES closed_polygon_test.cc fourier_fit_test.cc joint_function_fit_test.cc
          fourier_least_squares_test.cc wrist_angle_fit_test.cc
  DEPS sixbar_trajectory sixbar_io)
