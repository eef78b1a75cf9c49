# Fuzz targets (libFuzzer), built only with -DSIXBAR_BUILD_FUZZ=ON and clang; fuzz/run.sh configures,
# builds and runs them (docs/robustness.md). Not part of ctest.
set(SIXBAR_FUZZ_TARGETS bertini motion linkage tasks functions set_file checkpoint)
foreach(target ${SIXBAR_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_${target}.cc)
  target_link_libraries(fuzz_${target} PRIVATE sixbar_io sixbar_homotopy sixbar_mechanism sixbar_synthesis
                                               sixbar_trajectory)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  sixbar_configure_target(fuzz_${target})
endforeach()
