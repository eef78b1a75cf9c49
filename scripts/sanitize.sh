#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer, in build-sanitize/, for a
# developer to run before stopping (docs/robustness.md, "Sanitizer build"). It is not run by .ci/run: it
# roughly triples the suite's time (the trackers run 2-3x slower instrumented), which would push CI past
# its limit.
#   bash scripts/sanitize.sh                 # build everything, run every test
#   bash scripts/sanitize.sh -R 'io_test|hostile'   # extra arguments go to ctest
#   SANITIZE_TARGETS="sixbar io_test" bash scripts/sanitize.sh -R io_test   # build only these targets
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-sanitize
flags="-g -O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DSIXBAR_BUILD_BENCH=OFF \
  ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER}
cmake --build "$build" ${SANITIZE_TARGETS:+--target $SANITIZE_TARGETS}
# Leak checking is off: thread-local scratch buffers of the trackers are freed at thread exit, which
# LeakSanitizer reports for the main thread. Every other report fails the test that caused it.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# Under mpirun the sanitizers see Open MPI's own allocations; the MPI suites are left to the plain build.
ctest --test-dir "$build" --output-on-failure -j2 -E '^Mpi' --timeout 1500 "$@"
