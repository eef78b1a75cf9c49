# Tests of src/parallel, run under `mpirun -np 2` on this machine: rank 0 runs the cases, rank 1 serves
# (mpi_test_main.cc). Each case is its own ctest test; PROCESSORS 2 keeps ctest -j2 from running two
# MPI jobs at once on a 2-core machine.
add_executable(parallel_test
  mpi_test_main.cc mpi_remote_tracking_test.cc mpi_monodromy_test.cc mpi_synthesis_test.cc)
target_link_libraries(parallel_test PRIVATE sixbar_parallel sixbar_synthesis sixbar_test_support GTest::gtest)
sixbar_configure_target(parallel_test)

# As root (CI), in containers, oversubscribed, shared memory only, launched locally without ssh.
set(SIXBAR_MPI_TEST_ENVIRONMENT
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  OMPI_MCA_rmaps_base_oversubscribe=1
  OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
  OMPI_MCA_plm=isolated OMPI_MCA_pml=ob1)

function(sixbar_mpi_test name filter)
  add_test(NAME ${name}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS} $<TARGET_FILE:parallel_test>
            ${MPIEXEC_POSTFLAGS} --gtest_filter=${filter})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "${SIXBAR_MPI_TEST_ENVIRONMENT}" PROCESSORS 2 TIMEOUT 120 LABELS slow
    FAIL_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

sixbar_mpi_test(MpiRemoteTracking.TrackPathsGivesTheThreadedEndpointsPathByPath
                MpiRemoteTracking.TrackPathsGivesTheThreadedEndpointsPathByPath)
sixbar_mpi_test(MpiRemoteTracking.LockstepPathsEndBitwiseAsInTheThreadedRun
                MpiRemoteTracking.LockstepPathsEndBitwiseAsInTheThreadedRun)
sixbar_mpi_test(MpiRemoteTracking.RefusesASystemTheOtherRanksDoNotServe
                MpiRemoteTracking.RefusesASystemTheOtherRanksDoNotServe)
sixbar_mpi_test(MpiMonodromy.CyclicFiveWithDihedralGroupClosesAtTheThreadedSeventyOrbitsTimesTen
                MpiMonodromy.CyclicFiveWithDihedralGroupClosesAtTheThreadedSeventyOrbitsTimesTen)
sixbar_mpi_test(MpiSynthesis.PlantedTaskGivesTheThreadedCountsAndLinkages
                MpiSynthesis.PlantedTaskGivesTheThreadedCountsAndLinkages)

# The command line under mpirun: a plain test that launches `mpirun -np 2 sixbar synthesize` itself.
add_executable(parallel_cli_test mpi_cli_test.cc)
target_link_libraries(parallel_cli_test PRIVATE sixbar_synthesis nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
sixbar_configure_target(parallel_cli_test)
target_compile_definitions(parallel_cli_test PRIVATE SIXBAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SIXBAR_BINARY_DIR="${PROJECT_BINARY_DIR}" SIXBAR_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(parallel_cli_test sixbar)
foreach(name SynthesizeUnderMpirunWritesTheThreadedResults SynthesizeFromATaskSpaceSetUnderMpirunWritesTheThreadedResults)
  add_test(NAME MpiCli.${name} COMMAND parallel_cli_test --gtest_filter=MpiCli.${name})
  set_tests_properties(MpiCli.${name} PROPERTIES
    ENVIRONMENT "${SIXBAR_MPI_TEST_ENVIRONMENT}" PROCESSORS 2 TIMEOUT 120 LABELS slow)
endforeach()
