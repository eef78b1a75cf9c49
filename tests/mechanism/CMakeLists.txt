# Tests of src/mechanism, one file per header.
sixbar_test(mechanism_test
  SOURCES
    linkage_test.cc
    synthesis_system_test.cc
    symmetry_test.cc
    position_analysis_test.cc
    crank_turn_test.cc
    function_analysis_test.cc
    uneliminated_system_test.cc
    task_space_system_test.cc
    tracked_turn_test.cc
  DEPS sixbar_mechanism sixbar_test_support
  SLOW_TESTS TrackedCrankTurn.AgreesWithTheReference)
