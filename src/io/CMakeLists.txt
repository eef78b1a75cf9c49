sixbar_library(io
  SOURCES json_file.cc svg.cc motion_file.cc functions_file.cc solutions_file.cc
    linkage_file.cc linkage_drawing.cc output_folder.cc
    task_spec_file.cc candidates_file.cc linkages_csv.cc
  DEPS nlohmann_json::nlohmann_json sixbar_kinematics sixbar_trajectory sixbar_candidates)
