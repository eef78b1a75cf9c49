# The trajectory library (docs/equations.md §8): polygon discretization, crank pairing, periodic Fourier fits, and
# the stage from a target motion to joint functions (uses kinematics for the inverse kinematics).
sixbar_eigen_sources(fourier_least_squares.cc)
sixbar_library(trajectory
  SOURCES closed_polygon.cc crank_pairing.cc fourier_series.cc fourier_fit.cc angle_unwrap.cc
          joint_function_fit.cc fourier_least_squares.cc wrist_angle_fit.cc
  DEPS sixbar_kinematics Eigen3::Eigen)
