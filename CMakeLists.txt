cmake_minimum_required(VERSION 3.22)
project(sixbar VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SIXBAR_NATIVE "Tune for this machine's CPU (-march=native)" ON)
option(SIXBAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SIXBAR_BUILD_BENCH "Build the benchmarks under bench/" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SixbarTarget)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS context)
find_package(MPI REQUIRED COMPONENTS CXX)

# Libraries, in dependency order (DESIGN.md §4).
add_subdirectory(src/io)
add_subdirectory(src/kinematics)
add_subdirectory(src/trajectory)
add_subdirectory(src/homotopy)
add_subdirectory(src/validation)
add_subdirectory(src/mechanism)
add_subdirectory(src/synthesis)
add_subdirectory(src/candidates)
add_subdirectory(src/device)
add_subdirectory(src/parallel)
add_subdirectory(src/app)

if(SIXBAR_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SIXBAR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
