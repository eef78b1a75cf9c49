# Known problems that validate the homotopy engine (issue 5, item 4; docs/validation.md).
sixbar_library(validation
  SOURCES fourbar_nine_point.cc fourbar_cognates.cc nine_point_solve.cc
  DEPS sixbar_homotopy)
sixbar_eigen_sources(nine_point_solve.cc)
