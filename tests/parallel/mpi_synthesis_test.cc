// Synthesis of a planted task with paths on another MPI rank: the same summary counts and the same
// linkages, bitwise, as the threaded run, and the planted linkage among them.
#include <algorithm>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "homotopy/path_result.h"
#include "support/planting.h"
#include "mechanism/synthesis_system.h"
#include "mpi_test_session.h"
#include "parallel/mpi_remote_tracking.h"
#include "synthesis/generic_set.h"
#include "support/planted_preimage.h"
#include "synthesis/synthesize.h"
#include "support/planted_cases.h"

namespace sixbar::parallel {
namespace {

using homotopy::Complex;

using mechanism::joint_distance;

bool same_bits(const mechanism::Linkage& a, const mechanism::Linkage& b) {
  const Complex pa[] = {a.C, a.D, a.F, a.G, a.H}, pb[] = {b.C, b.D, b.F, b.G, b.H};
  return std::memcmp(pa, pb, sizeof pa) == 0;
}

// As in tests/synthesis: a small generic set (monodromy stopped after a few orbits) plus the planted
// linkage's own path, its preimage at the generic parameters along the arc synthesis tracks back.
TEST(MpiSynthesis, PlantedTaskGivesTheThreadedCountsAndLinkages) {
  SIXBAR_REQUIRE_MPI_RANKS();
  synthesis::GenericSet generic = testing::small_generic_set(7, 10);
  ASSERT_GE(generic.orbits(), 10u);

  std::mt19937_64 rng(2024);
  auto planted = mechanism::plant_task(rng);
  ASSERT_TRUE(planted.has_value());
  const mechanism::Parameters task = mechanism::task_parameters(planted->tasks);
  synthesis::SynthesisOptions options;
  options.threads = 2;
  options.seed = 1;
  const mechanism::SynthesisSystem system;
  const synthesis::PlantedPreimage planted_path =
      synthesis::planted_preimage(task, planted->linkage, generic, options.seed);
  const homotopy::PathResult& exact = planted_path.at_task;
  ASSERT_TRUE(homotopy::is_success(exact.code));
  const homotopy::PathResult& pre = planted_path.preimage;
  ASSERT_TRUE(homotopy::is_success(pre.code)) << homotopy::to_string(pre.code);
  generic.representatives.insert(generic.representatives.end(), pre.x.begin(), pre.x.end());

  const synthesis::SynthesisResult threaded = synthesis::synthesize(task, generic, options);
  MpiRemoteTracking remote(*testing::session, system);
  options.threads = 1;
  // One local path at a time: four local lanes can claim all 11 paths before the other rank's first
  // round trip. The threaded run keeps four lanes; their endpoints are one path's at a time bit for bit.
  options.lanes = 1;
  options.remote = &remote;
  const synthesis::SynthesisResult mixed = synthesis::synthesize(task, generic, options);
  EXPECT_GT(remote.paths_tracked(), 0u) << "no path went to the other rank";

  const auto &a = threaded.summary, &b = mixed.summary;
  EXPECT_EQ(b.paths, a.paths);
  EXPECT_EQ(b.finite_nonsingular, a.finite_nonsingular);
  EXPECT_EQ(b.physical, a.physical);
  EXPECT_EQ(b.at_infinity, a.at_infinity);
  EXPECT_EQ(b.singular, a.singular);
  EXPECT_EQ(b.failed, a.failed);
  EXPECT_EQ(b.double_double, a.double_double);
  ASSERT_EQ(mixed.linkages.size(), threaded.linkages.size());
  for (std::size_t k = 0; k < threaded.linkages.size(); ++k) {
    EXPECT_TRUE(same_bits(mixed.linkages[k].linkage, threaded.linkages[k].linkage)) << "linkage " << k;
    EXPECT_EQ(mixed.linkages[k].path, threaded.linkages[k].path);
    EXPECT_EQ(mixed.linkages[k].member, threaded.linkages[k].member);
  }
  const mechanism::Linkage exact_linkage = planted_path.linkage();
  double best = 1e300;
  for (const auto& s : mixed.linkages) best = std::min(best, joint_distance(s.linkage, exact_linkage));
  EXPECT_LT(best, 1e-8) << "the planted linkage is not among the " << b.physical << " physical solutions";
}

}  // namespace
}  // namespace sixbar::parallel
