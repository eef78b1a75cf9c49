# The io plumbing that every layer may use (no file format of its own): the input error, JSON files, the
# output folder that publishes all files or none.
sixbar_library(io_base
  SOURCES json_file.cc output_folder.cc
  HEADERS input_error.h json_file.h output_folder.h
  DEPS nlohmann_json::nlohmann_json)

# The file formats and drawings of the stages up to the candidates (no numerics).
sixbar_library(io
  SOURCES svg.cc motion_file.cc functions_file.cc solutions_file.cc
    linkage_file.cc linkage_drawing.cc
    task_spec_file.cc candidates_file.cc linkages_csv.cc stage_ledger.cc synthesis_summary_file.cc analysis_file.cc
    solve_summary_file.cc
  HEADERS svg.h motion_file.h functions_file.h solutions_file.h linkage_file.h linkage_drawing.h
    task_spec_file.h candidates_file.h linkages_csv.h stage_ledger.h synthesis_summary_file.h analysis_file.h
    solve_summary_file.h
  DEPS sixbar_io_base nlohmann_json::nlohmann_json sixbar_kinematics sixbar_trajectory sixbar_homotopy
    sixbar_mechanism sixbar_synthesis sixbar_candidates)

# The device stage's files (device.json, generator.json, DXF, dimension tables, simulation results,
# figures): a library of its own so that only the device commands link dxflib and the device library.
find_path(DXFLIB_INCLUDE_DIR dxflib/dl_dxf.h REQUIRED)
find_library(DXFLIB_LIBRARY dxflib REQUIRED)
sixbar_library(device_io
  SOURCES generator_file.cc device_file.cc dxf_file.cc device_dimensions_file.cc
    device_simulation_file.cc device_figures.cc
  HEADERS generator_file.h device_file.h dxf_file.h device_dimensions_file.h device_simulation_file.h
    device_figures.h
  DEPS sixbar_io sixbar_device ${DXFLIB_LIBRARY})
target_include_directories(sixbar_device_io PRIVATE ${DXFLIB_INCLUDE_DIR})
