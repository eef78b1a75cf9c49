sixbar_test(homotopy_test
  SOURCES double_double_test.cc
  DEPS sixbar_homotopy)
