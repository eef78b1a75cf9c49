#pragma once
// The MPI session of the test binary (mpi_test_main.cc), for the cases on rank 0.
#include <gtest/gtest.h>

#include "parallel/mpi_session.h"
#include "synthesis/generic_set.h"

namespace sixbar::parallel::testing {

extern MpiSession* session;

// Skips the calling test unless it runs on rank 0 of an MPI run with at least two ranks.
#define SIXBAR_REQUIRE_MPI_RANKS()                                                                        \
  do {                                                                                                   \
    if (!::sixbar::parallel::testing::session->active() || ::sixbar::parallel::testing::session->size() < 2) \
      GTEST_SKIP() << "needs mpirun -np 2 (ctest runs it so)";                                          \
  } while (false)

// A small generic Stephenson II set: monodromy on two threads stopped after `orbits` orbits.
inline synthesis::GenericSet small_generic_set(std::uint64_t seed, std::size_t orbits) {
  synthesis::GenericSetOptions options;
  options.threads = 2;
  options.seed = seed;
  options.target_orbits = orbits;
  return synthesis::compute_generic_set(options);
}

}  // namespace sixbar::parallel::testing
