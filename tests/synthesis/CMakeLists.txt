# Tests of src/synthesis (start pairs, the generic set and its file, synthesis from planted linkages).
sixbar_test(synthesis_test
  SOURCES synthesis_test.cc tracker_presets_test.cc
  DEPS sixbar_synthesis sixbar_test_support nlohmann_json::nlohmann_json)
sixbar_test(planted_preimage_test
  SOURCES planted_preimage_test.cc
  DEPS sixbar_synthesis sixbar_test_support nlohmann_json::nlohmann_json)
sixbar_test(task_space_set_test
  SOURCES task_space_set_test.cc
  DEPS sixbar_synthesis sixbar_test_support
  SLOW_TESTS TaskSpaceSet.ClosingKeepsEveryOrbitAndAddsSolutions)
sixbar_test(route_pilot_test
  SOURCES route_pilot_test.cc
  DEPS sixbar_synthesis sixbar_test_support)
sixbar_test(cognate_rescue_test
  SOURCES cognate_rescue_test.cc
  DEPS sixbar_synthesis sixbar_test_support)
sixbar_test(cognate_choice_test
  SOURCES cognate_choice_test.cc
  DEPS sixbar_synthesis sixbar_test_support)
sixbar_test(monodromy_lockstep_test
  SOURCES monodromy_lockstep_test.cc
  DEPS sixbar_synthesis sixbar_test_support)
sixbar_test(finite_orbits_test
  SOURCES finite_orbits_test.cc
  DEPS sixbar_synthesis sixbar_test_support nlohmann_json::nlohmann_json)
sixbar_test(lost_retrack_test
  SOURCES lost_retrack_test.cc
  DEPS sixbar_synthesis sixbar_test_support nlohmann_json::nlohmann_json)
