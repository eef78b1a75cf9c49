sixbar_library(io
  SOURCES json_file.cc svg.cc
  DEPS nlohmann_json::nlohmann_json)
