sixbar_library(io
  SOURCES json_file.cc svg.cc motion_file.cc functions_file.cc solutions_file.cc
    linkage_file.cc linkage_drawing.cc output_folder.cc
    task_spec_file.cc candidates_file.cc linkages_csv.cc stage_ledger.cc
  DEPS nlohmann_json::nlohmann_json sixbar_kinematics sixbar_trajectory sixbar_candidates)

# The device stage's files (device.json, generator.json, DXF, dimension tables, simulation results,
# figures): a library of its own so that only the device commands link dxflib and the device library.
find_path(DXFLIB_INCLUDE_DIR dxflib/dl_dxf.h REQUIRED)
find_library(DXFLIB_LIBRARY dxflib REQUIRED)
sixbar_library(device_io
  SOURCES generator_file.cc device_file.cc dxf_file.cc device_dimensions_file.cc
    device_simulation_file.cc device_figures.cc
  DEPS sixbar_io sixbar_device ${DXFLIB_LIBRARY})
target_include_directories(sixbar_device_io PRIVATE ${DXFLIB_INCLUDE_DIR})
