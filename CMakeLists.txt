cmake_minimum_required(VERSION 3.22)
project(sixbar VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SIXBAR_NATIVE "Tune for this machine's CPU (-march=native)" ON)
option(SIXBAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SIXBAR_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(SIXBAR_BUILD_FUZZ "Build the libFuzzer targets under fuzz/ (clang; fuzz/run.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SixbarTarget)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS context)
find_package(MPI REQUIRED COMPONENTS CXX)

# Libraries, in dependency order (README.md, "Layout").
add_subdirectory(src/concurrency)
add_subdirectory(src/io)
add_subdirectory(src/kinematics)
add_subdirectory(src/trajectory)
add_subdirectory(src/homotopy)
add_subdirectory(src/mechanism)
add_subdirectory(src/synthesis)
add_subdirectory(src/candidates)
add_subdirectory(src/device)
add_subdirectory(src/parallel)
add_subdirectory(src/report)
add_subdirectory(src/app)

# What tests and benchmarks share and the product does not hold: planted answers, known problems.
if(SIXBAR_BUILD_TESTS OR SIXBAR_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()

if(SIXBAR_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SIXBAR_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(SIXBAR_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
