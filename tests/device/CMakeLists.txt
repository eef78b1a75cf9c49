# Tests of src/device (one file per header) and of the device stage's files in src/io.
sixbar_test(device_test
  SOURCES simulation_test.cc packaging_test.cc device_files_test.cc fabrication_outline_test.cc
  DEPS sixbar_device sixbar_device_io sixbar_test_support)
