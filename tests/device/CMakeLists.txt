# Tests of src/device, one file per header.
sixbar_test(device_test
  SOURCES simulation_test.cc packaging_test.cc
  DEPS sixbar_device)
