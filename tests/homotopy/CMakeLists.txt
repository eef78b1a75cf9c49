sixbar_test(homotopy_test
  SOURCES double_double_test.cc dd_lanes_test.cc
  DEPS sixbar_homotopy)
sixbar_test(homotopy_input_test
  SOURCES bertini_parser_test.cc polynomial_system_test.cc
  DEPS sixbar_homotopy)
sixbar_test(solve_system_test
  SOURCES solve_system_test.cc
  DEPS sixbar_homotopy)
sixbar_test(deflated_newton_test
  SOURCES deflated_newton_test.cc
  DEPS sixbar_homotopy)

# Monodromy, solution store and set files (issue 5).
sixbar_test(monodromy_test
  SOURCES monodromy_test.cc capture_recapture_test.cc solution_store_test.cc set_file_test.cc distinct_endpoints_test.cc
  DEPS sixbar_homotopy
  SLOW_TESTS Monodromy.EveryUsableGraphShapeClosesAtTheSameCount)

# The tracker, homotopies and batches (issue 3).
sixbar_test(tracker_test
  SOURCES tracker_test.cc tracker_options_test.cc batch_lu_test.cc lane_group_test.cc lockstep_tracker_test.cc
  DEPS sixbar_homotopy
  SLOW_TESTS Tracker.CyclicSevenHasAll924SolutionsFromItsTotalDegreeStart:Solve.PathsSideBySideEndWhereOnePathAtATimeEnds)
