# The mechanism library (DESIGN.md §4); sources are listed here as they are added.
sixbar_library(mechanism
  SOURCES
    linkage.cc
    synthesis_system.cc
    symmetry.cc
    task_positions.cc
    position_analysis.cc
    crank_turn.cc
    function_analysis.cc
    newton.cc
    planting.cc
  DEPS sixbar_homotopy Eigen3::Eigen)
# GCC 12 reports a false -Wmaybe-uninitialized inside its own AVX-512 intrinsics when Eigen's eigenvalue
# solver is built with -march=native (GCC bug 105593); only the file that uses that solver opts out.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(position_analysis.cc PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
