# Tests of the sixbar command line, run as a user would (all labelled slow: each runs the binary on real work).
sixbar_test(fit_cli_test
  SOURCES fit_cli_test.cc
  DEPS nlohmann_json::nlohmann_json
  SLOW)
add_dependencies(fit_cli_test sixbar)
sixbar_test(solve_system_cli_test
  SOURCES solve_system_cli_test.cc
  DEPS nlohmann_json::nlohmann_json sixbar_io
  SLOW)
add_dependencies(solve_system_cli_test sixbar)
sixbar_test(analyze_cli_test
  SOURCES analyze_cli_test.cc
  DEPS nlohmann_json::nlohmann_json
  SLOW)
add_dependencies(analyze_cli_test sixbar)
sixbar_test(generic_cli_test
  SOURCES generic_cli_test.cc
  DEPS sixbar_synthesis
  SLOW)
add_dependencies(generic_cli_test sixbar)
sixbar_test(verify_cli_test
  SOURCES verify_cli_test.cc
  DEPS sixbar_synthesis nlohmann_json::nlohmann_json
  SLOW)
add_dependencies(verify_cli_test sixbar)
sixbar_test(candidates_cli_test
  SOURCES candidates_cli_test.cc
  DEPS sixbar_io sixbar_candidates sixbar_test_support nlohmann_json::nlohmann_json
  SLOW)
add_dependencies(candidates_cli_test sixbar)
sixbar_test(device_cli_test
  SOURCES device_cli_test.cc
  DEPS sixbar_device_io sixbar_device sixbar_test_support nlohmann_json::nlohmann_json
  SLOW)
add_dependencies(device_cli_test sixbar)
sixbar_test(hostile_cli_test
  SOURCES hostile_cli_test.cc
  DEPS sixbar_synthesis nlohmann_json::nlohmann_json
  SLOW)
add_dependencies(hostile_cli_test sixbar)
sixbar_test(design_cli_test
  SOURCES design_cli_test.cc
  DEPS sixbar_io sixbar_device_io sixbar_mechanism sixbar_test_support nlohmann_json::nlohmann_json
  SLOW)
add_dependencies(design_cli_test sixbar)
