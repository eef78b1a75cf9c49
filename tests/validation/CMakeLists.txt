# Tests of src/validation: the nine-point four-bar problem (issue 5, item 4).
sixbar_test(validation_test
  SOURCES fourbar_nine_point_test.cc fourbar_cognates_test.cc nine_point_solve_test.cc
  DEPS sixbar_test_support
  SLOW_TESTS NinePointMonodromy.*)
