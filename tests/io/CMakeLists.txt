sixbar_test(io_test
  SOURCES json_file_test.cc svg_test.cc output_folder_test.cc
  DEPS sixbar_io)

sixbar_test(motion_file_test
  SOURCES motion_file_test.cc
  DEPS sixbar_io)
