#include "device/packaging.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "device/dimension_table.h"
#include "device_test_support.h"
#include "mechanism/crank_turn.h"
#include "mechanism/function_analysis.h"
#include "support/planting.h"

namespace sixbar::device {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// A random linkage whose working branch is open (the crank does not turn fully), with its analysis.
struct Locking {
  mechanism::Linkage linkage;
  mechanism::FunctionAnalysis analysis;
};
Locking locking_linkage(unsigned seed) {
  std::mt19937_64 rng(seed);
  while (true) {
    Locking l{mechanism::random_linkage(rng), {}};
    l.analysis = mechanism::analyze_function_generator(l.linkage);
    if (l.analysis.working_branch >= 0 && !l.analysis.crank_fully_rotates) return l;
  }
}

TEST(BranchFollower, FollowsTheWorkingBranchOfTheCrankTurnAnalysis) {
  for (Joint j : trajectory::kJoints) {
    const testing::PlantedGenerator g = testing::planted_generator(j);
    BranchFollower follower(g.design.linkage, {});
    for (int k = 1; k <= 200; ++k) {
      const double phi = 2 * kTwoPi * k / 200;  // two turns
      ASSERT_TRUE(follower.advance_to(phi)) << "joint " << trajectory::joint_letter(j) << " phi " << phi;
      EXPECT_NEAR(mechanism::wrap_angle(follower.state().psi - g.own(phi)), 0.0, 1e-10);
      EXPECT_LT(mechanism::loop_residual(g.design.linkage, phi, follower.state().configuration), 1e-10);
    }
  }
}

TEST(BranchFollower, StopsAtTheTurningPointWhereTheWorkingBranchEnds) {
  for (unsigned seed : {7u, 8u, 9u}) {
    const Locking l = locking_linkage(seed);
    const mechanism::Branch& w = l.analysis.turn.branches[std::size_t(l.analysis.working_branch)];
    BranchFollower follower(l.linkage, {});
    EXPECT_FALSE(follower.advance_to(kTwoPi));
    ASSERT_TRUE(follower.event().has_value());
    EXPECT_EQ(follower.event()->kind, FollowEventKind::kDeadPoint);
    // The branch's cumulative phi is 0 at the assembly only modulo a turn.
    const double gap = std::remainder(follower.event()->phi - w.phi.back(), kTwoPi);
    EXPECT_NEAR(gap, 0.0, 1e-6) << "seed " << seed;
  }
}

TEST(Packaging, ALockingGeneratorIsReportedWithTheCrankAngle) {
  std::array<GeneratorDesign, 4> designs;
  for (Joint j : trajectory::kJoints) designs[std::size_t(j)] = testing::planted_generator(j).design;
  const Locking l = locking_linkage(7);
  designs[2].linkage = l.linkage;
  designs[2].phi_start = 1.0;
  PackagingOptions loose;
  loose.min_transmission = 0;
  const Packaging p = package_device(testing::magpie_chain_motion(), designs, loose);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.issue->joint, Joint::C);
  EXPECT_EQ(p.issue->kind, PackagingFailure::kLocks);
  const mechanism::Branch& w = l.analysis.turn.branches[std::size_t(l.analysis.working_branch)];
  EXPECT_NEAR(std::remainder(p.issue->phi - w.phi.back(), kTwoPi), 0.0, 1e-6);
  EXPECT_NEAR(std::remainder(p.issue->theta - 1.0 - p.issue->phi, kTwoPi), 0.0, 1e-12);
  EXPECT_NE(p.issue->describe().find("generator C locks at crank angle"), std::string::npos);
  EXPECT_FALSE(p.checks[2].crank_fully_rotates);
  for (std::size_t i : {0u, 1u, 3u}) EXPECT_TRUE(p.checks[i].crank_fully_rotates);
}

TEST(Packaging, ScalesEachGeneratorToTheEnvelopeWithThePapersTransmissions) {
  std::array<GeneratorDesign, 4> designs;
  for (Joint j : trajectory::kJoints) designs[std::size_t(j)] = testing::planted_generator(j).design;
  PackagingOptions o;
  o.min_transmission = 0;
  o.envelope = 2.5;
  const Packaging p = package_device(testing::magpie_chain_motion(), designs, o);
  ASSERT_TRUE(p.ok()) << p.issue->describe();
  EXPECT_EQ(p.device[Joint::A].transmission.kind, TransmissionKind::kBevel);
  EXPECT_EQ(p.device[Joint::B].transmission.kind, TransmissionKind::kDirect);
  EXPECT_EQ(p.device[Joint::C].transmission.kind, TransmissionKind::kPulley);
  EXPECT_EQ(p.device[Joint::D].transmission.kind, TransmissionKind::kPulley);
  for (Joint j : trajectory::kJoints) {
    const GeneratorCheck& c = p.checks[std::size_t(j)];
    const double side = std::max(c.footprint_width, c.footprint_height) * p.device[j].scale;
    EXPECT_NEAR(side, 2.5, 1e-12);
    EXPECT_EQ(p.device[j].placement.layer, static_cast<int>(j));
    EXPECT_LE(c.transmission_min, c.transmission_max);
  }
  // The default envelope is a fraction of l1.
  const Packaging d = package_device(testing::magpie_chain_motion(), designs, *packaging_preset("default"));
  EXPECT_NEAR(d.envelope, 1.8, 1e-15);
}

TEST(Packaging, ATransmissionAngleBelowTheMinimumIsReportedWhereItHappens) {
  std::array<GeneratorDesign, 4> designs;
  for (Joint j : trajectory::kJoints) designs[std::size_t(j)] = testing::planted_generator(j).design;
  PackagingOptions o;
  o.min_transmission = 0;
  const Packaging free = package_device(testing::magpie_chain_motion(), designs, o);
  // Ask for slightly more than generator B achieves: it, and only the first such, is named.
  o.min_transmission = free.checks[1].transmission_worst + 1e-3;
  const Packaging p = package_device(testing::magpie_chain_motion(), designs, o);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.issue->kind, PackagingFailure::kTransmission);
  EXPECT_LT(p.issue->value, o.min_transmission);
  EXPECT_GE(p.issue->theta, 0.0);
  EXPECT_LT(p.issue->theta, kTwoPi);
  EXPECT_TRUE(p.checks[1].issue.has_value());
}

TEST(DimensionTable, LinkLengthsAreTheDistancesBetweenThePlacedPivots) {
  std::array<GeneratorDesign, 4> designs;
  for (Joint j : trajectory::kJoints) designs[std::size_t(j)] = testing::planted_generator(j).design;
  PackagingOptions o;
  o.min_transmission = 0;
  Packaging p = package_device(testing::magpie_chain_motion(), designs, o);
  p.device[Joint::B].placement.angle = 0.7;  // a turned generator keeps its lengths
  const DimensionTable t = dimension_table(p.device, p.checks);
  for (const GeneratorDimensions& g : t.generators) {
    EXPECT_NEAR(g.pivot('A').x, 0.0, 1e-15);
    EXPECT_NEAR(g.pivot('A').y, 0.0, 1e-15);
    for (const LinkDimension& link : g.links) {
      const PivotPosition& a = g.pivot(link.name[0]);
      const PivotPosition& b = g.pivot(link.name[1]);
      EXPECT_NEAR(link.length, std::hypot(a.x - b.x, a.y - b.y), 1e-12) << link.name;
    }
    EXPECT_NEAR(g.links[0].length, g.scale, 1e-15);
    EXPECT_NEAR(std::max(g.footprint_width, g.footprint_height), p.envelope, 1e-12);  // scaled to the envelope
    EXPECT_DOUBLE_EQ(g.transmission_worst, std::min(g.transmission_min, std::numbers::pi - g.transmission_max));
  }
  EXPECT_NEAR(std::atan2(t.generators[1].pivot('B').y, t.generators[1].pivot('B').x), 0.7, 1e-14);
}

TEST(Device, ValidateNamesTheInconsistentItem) {
  std::array<GeneratorDesign, 4> designs;
  for (Joint j : trajectory::kJoints) designs[std::size_t(j)] = testing::planted_generator(j).design;
  PackagingOptions o;
  o.min_transmission = 0;
  const Device good = package_device(testing::magpie_chain_motion(), designs, o).device;
  EXPECT_FALSE(validate(good).has_value());
  auto item = [](Device d) { return validate(d).value_or(DeviceIssue{"(none)", ""}).item; };
  Device d = good;
  d[Joint::B].scale = 0;
  EXPECT_EQ(item(d), "generators.B.scale");
  d = good;
  d[Joint::C].transmission.sign = 2;
  EXPECT_EQ(item(d), "generators.C.transmission.sign");
  d = good;
  d[Joint::D].placement.layer = 1;
  EXPECT_EQ(item(d), "generators.D.placement.layer");
  d = good;
  d[Joint::A].joint = Joint::B;
  EXPECT_EQ(item(d), "generators.A.joint");
  d = good;
  d[Joint::A].assembly.psi = 1.0;
  EXPECT_EQ(item(d), "generators.A.assembly");
  d = good;
  d[Joint::C].phi_start = 1e300;  // would stall the crank-angle arithmetic
  EXPECT_EQ(item(d), "generators.C.phi_start");
  d = good;
  d[Joint::B].transmission.ratio = 0;
  EXPECT_EQ(item(d), "generators.B.transmission.ratio");
  d = good;
  d.motion.chain.l2 = -1;
  EXPECT_EQ(item(d), "motion.chain.l2");
}

}  // namespace
}  // namespace sixbar::device
