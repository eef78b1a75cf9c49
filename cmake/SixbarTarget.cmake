# Per-target settings: C++20, warnings on, optional CPU tuning. No global flags (docs/equations.md §8).
function(sixbar_configure_target target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Wnull-dereference)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # Complex products and quotients inline, without the C99 Annex G inf/NaN recovery (a branch and a
    # library call per product otherwise): the numerics keep |z| far below 1e154 and treat non-finite
    # values as failures themselves. Measured 1.8x on katsura-10 (docs/homotopy.md). GCC only: clang 14
    # has no such flag (the clang builds are the fuzz and sanitizer builds, docs/robustness.md).
    target_compile_options(${target} PRIVATE -fcx-limited-range)
    # GCC notes that passing the lanes' vector types by value would change the ABI between code built with
    # and without AVX (AVX-512): every translation unit here is built with the same flags.
    target_compile_options(${target} PRIVATE -Wno-psabi)
  endif()
  if(SIXBAR_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()

# sixbar_eigen_sources(FILES ...): sources that call Eigen's dense decompositions are compiled without
# AVX-512. GCC 12 raises false -Wmaybe-uninitialized warnings inside Eigen's AVX-512 complex kernels, and
# those small eigenvalue problems gain nothing from it; the lanes of the path trackers do (512-bit vectors
# on a CPU with 512-bit units: docs/benchmarks.md, "Eleventh session"). Call it where the target is made.
function(sixbar_eigen_sources)
  if(SIXBAR_NATIVE)
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS -mno-avx512f)
  endif()
endfunction()

# sixbar_include_root(ROOT FOLDER [HEADERS ...]): a build-tree include root under which `FOLDER/x.h` names
# the file x.h of the current source folder, and nothing else does. Without HEADERS the root holds one link
# FOLDER -> the source folder; with HEADERS it holds a folder FOLDER of links to those headers alone (for
# several libraries sharing one source folder). A target that uses the root as its include directory can
# then include another library's headers only by linking that library (README.md, "Layout").
function(sixbar_include_root root folder)
  cmake_parse_arguments(ARG "" "" "HEADERS" ${ARGN})
  set(at ${root}/${folder})
  # Clear what an earlier configure left, removing links and never what they point to.
  if(IS_SYMLINK ${at})
    file(REMOVE ${at})
  elseif(IS_DIRECTORY ${at})
    file(GLOB stale LIST_DIRECTORIES true ${at}/*)
    foreach(link ${stale})
      file(REMOVE ${link})
    endforeach()
    file(REMOVE ${at})
  endif()
  if(ARG_HEADERS)
    file(MAKE_DIRECTORY ${at})
    foreach(header ${ARG_HEADERS})
      file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${header} ${at}/${header} SYMBOLIC)
    endforeach()
  else()
    file(MAKE_DIRECTORY ${root})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${at} SYMBOLIC)
  endif()
endfunction()

# sixbar_library(NAME SOURCES ... DEPS ... [HEADERS ...]): a library of a folder under src/. Its headers are
# visible, as "FOLDER/x.h", only to itself and to what links it: each library has its own include root
# (sixbar_include_root; HEADERS: the headers it owns, where several libraries share the folder).
function(sixbar_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;HEADERS" ${ARGN})
  add_library(sixbar_${name} STATIC ${ARG_SOURCES})
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(root ${PROJECT_BINARY_DIR}/include/${name})
  sixbar_include_root(${root} ${folder} HEADERS ${ARG_HEADERS})
  target_include_directories(sixbar_${name} PUBLIC ${root})
  target_link_libraries(sixbar_${name} PUBLIC ${ARG_DEPS})
  sixbar_configure_target(sixbar_${name})
endfunction()

# sixbar_test(NAME SOURCES ... DEPS ... [SLOW] [SLOW_TESTS FILTER] [TIMEOUT S]): one GoogleTest executable
# registered with ctest. Each test is labelled `fast` or `slow` (`ctest -L fast`: the developer's loop, in
# seconds): SLOW labels every test of the executable slow; SLOW_TESTS, a gtest filter ("A.B:C.*"), labels
# those slow and the rest fast. A test that takes more than about a second is slow.
function(sixbar_test name)
  cmake_parse_arguments(ARG "SLOW" "TIMEOUT;SLOW_TESTS" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  sixbar_configure_target(${name})
  target_compile_definitions(${name} PRIVATE
    SIXBAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SIXBAR_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(ARG_SLOW)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS slow)
  elseif(ARG_SLOW_TESTS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${ARG_SLOW_TESTS}"
                         PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS slow)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${ARG_SLOW_TESTS}"
                         PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS fast)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS fast)
  endif()
endfunction()
