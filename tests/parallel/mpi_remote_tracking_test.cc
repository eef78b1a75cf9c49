// Paths tracked on another MPI rank are the paths tracked here: homotopy::track_paths with an
// MpiRemoteTracking gives every endpoint bitwise equal to the threaded run's, in the same order.
#include "parallel/mpi_remote_tracking.h"

#include <cstring>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "../homotopy/cyclic_constants.h"
#include "homotopy/parameter_homotopy.h"
#include "homotopy/solve.h"
#include "mechanism/symmetry.h"
#include "mechanism/synthesis_system.h"
#include "mpi_test_session.h"
#include "synthesis/start_pair.h"

namespace sixbar::parallel {
namespace {

using homotopy::Complex;
using homotopy::Endpoint;
using homotopy::testing::CyclicWithConstants;

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool same_endpoint(const Endpoint& a, const Endpoint& b) {
  const auto &r = a.result, &s = b.result;
  if (a.path != b.path || a.is_real != b.is_real || a.duplicate != b.duplicate) return false;
  if (r.code != s.code || r.steps != s.steps || r.rejected_steps != s.rejected_steps ||
      r.cycle_number != s.cycle_number || r.used_double_double != s.used_double_double)
    return false;
  if (!same_bits(r.t, s.t) || !same_bits(r.residual, s.residual) || !same_bits(r.condition, s.condition)) return false;
  return r.x.size() == s.x.size() && std::memcmp(r.x.data(), s.x.data(), r.x.size() * sizeof(Complex)) == 0;
}

TEST(MpiRemoteTracking, TrackPathsGivesTheThreadedEndpointsPathByPath) {
  SIXBAR_REQUIRE_MPI_RANKS();
  const CyclicWithConstants system(5);
  const auto [x0, p0] = homotopy::testing::start_pair(system, 11);
  homotopy::SolveOptions threaded;
  threaded.threads = 2;
  std::vector<std::vector<Complex>> starts;
  homotopy::solve_total_degree(system, p0, threaded, [&](const Endpoint& e) {
    if (homotopy::is_success(e.result.code) && !e.duplicate) starts.push_back(e.result.x);
  });
  ASSERT_EQ(starts.size(), 70u);  // cyclic-5 has 70 isolated solutions for generic constants
  std::mt19937_64 rng(12);
  std::normal_distribution<double> g;
  std::vector<Complex> p1(p0.size());
  for (auto& v : p1) v = {g(rng), g(rng)};

  std::vector<Endpoint> here, there;
  const auto local = homotopy::solve_parameter_homotopy(system, p0, p1, starts, threaded,
                                                        [&](const Endpoint& e) { here.push_back(e); });
  MpiRemoteTracking remote(*testing::session, system);
  ASSERT_GE(remote.slots(), 1);
  homotopy::SolveOptions distributed = threaded;
  distributed.threads = 1;
  distributed.remote = &remote;
  const auto mixed = homotopy::solve_parameter_homotopy(system, p0, p1, starts, distributed,
                                                        [&](const Endpoint& e) { there.push_back(e); });
  EXPECT_GT(remote.paths_tracked(), 0u) << "no path went to the other rank";
  EXPECT_EQ(mixed.paths, local.paths);
  EXPECT_EQ(mixed.nonsingular_finite, local.nonsingular_finite);
  EXPECT_EQ(mixed.singular, local.singular);
  EXPECT_EQ(mixed.at_infinity, local.at_infinity);
  EXPECT_EQ(mixed.failed, local.failed);
  EXPECT_EQ(mixed.real, local.real);
  EXPECT_EQ(mixed.double_double, local.double_double);
  EXPECT_EQ(local.nonsingular_finite, 70u);
  ASSERT_EQ(there.size(), here.size());
  for (std::size_t k = 0; k < here.size(); ++k) EXPECT_TRUE(same_endpoint(here[k], there[k])) << "path " << k;
}

// In lock-step (SolveOptions::lockstep, the Stephenson II system evaluating in lanes) the other rank tracks
// its batches as the local threads do, LockstepTracker and the same conclusion: every endpoint bitwise the
// threaded run's. 60 paths: the members of a small generic set's orbits, to random parameters.
TEST(MpiRemoteTracking, LockstepPathsEndBitwiseAsInTheThreadedRun) {
  SIXBAR_REQUIRE_MPI_RANKS();
  const synthesis::GenericSet generic = testing::small_generic_set(5, 10);
  const mechanism::StephensonGroupAction group;
  std::vector<std::vector<Complex>> starts;
  std::vector<Complex> orbit(60);
  for (const auto& x : generic.representative_rows()) {
    const int members = group.orbit(x.data(), orbit.data()) ? 6 : 1;
    for (int k = 0; k < members; ++k) starts.emplace_back(orbit.begin() + 10 * k, orbit.begin() + 10 * k + 10);
  }
  ASSERT_GE(starts.size(), 50u);
  std::mt19937_64 rng(13);
  const std::vector<Complex> p1 = synthesis::random_stephenson_parameters(rng);
  const mechanism::SynthesisSystem system;
  ASSERT_TRUE(homotopy::ParameterHomotopy(system, generic.parameters, p1, 1.0).has_lanes());
  homotopy::SolveOptions threaded;
  threaded.threads = 2;
  threaded.lockstep = true;
  std::vector<Endpoint> here, there;
  const auto local = homotopy::solve_parameter_homotopy(system, generic.parameters, p1, starts, threaded,
                                                        [&](const Endpoint& e) { here.push_back(e); });
  MpiRemoteTracking remote(*testing::session, system);
  homotopy::SolveOptions distributed = threaded;
  distributed.threads = 1;
  distributed.remote = &remote;
  const auto mixed = homotopy::solve_parameter_homotopy(system, generic.parameters, p1, starts, distributed,
                                                        [&](const Endpoint& e) { there.push_back(e); });
  EXPECT_GT(remote.paths_tracked(), 0u) << "no path went to the other rank";
  EXPECT_EQ(mixed.nonsingular_finite, local.nonsingular_finite);
  EXPECT_EQ(mixed.steps, local.steps);
  EXPECT_GE(local.nonsingular_finite, starts.size() - 2);
  ASSERT_EQ(there.size(), here.size());
  for (std::size_t k = 0; k < here.size(); ++k) EXPECT_TRUE(same_endpoint(here[k], there[k])) << "path " << k;
}

TEST(MpiRemoteTracking, RefusesASystemTheOtherRanksDoNotServe) {
  SIXBAR_REQUIRE_MPI_RANKS();
  const CyclicWithConstants unserved(4);
  try {
    MpiRemoteTracking remote(*testing::session, unserved);
    FAIL() << "a rank accepted a system it does not serve";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cyclic-4-constants"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rank 1"), std::string::npos) << e.what();
  }
  // The ranks wait on: a served system still works afterwards.
  const CyclicWithConstants served(5);
  MpiRemoteTracking remote(*testing::session, served);
  EXPECT_GE(remote.slots(), 1);
}

}  // namespace
}  // namespace sixbar::parallel
