sixbar_library(homotopy
  SOURCES double_double.cc
  DEPS Eigen3::Eigen Threads::Threads)
