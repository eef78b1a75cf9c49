# Tests of src/report: the page's content, and the page in a headless browser (report_browser_test).
sixbar_test(report_test
  SOURCES report_test.cc synthetic_report.cc
  DEPS sixbar_report sixbar_mechanism sixbar_trajectory sixbar_io sixbar_test_support nlohmann_json::nlohmann_json)
sixbar_test(report_browser_test
  SOURCES report_browser_test.cc synthetic_report.cc
  DEPS sixbar_report sixbar_mechanism sixbar_trajectory sixbar_io sixbar_test_support nlohmann_json::nlohmann_json
  TIMEOUT 120
  SLOW)
