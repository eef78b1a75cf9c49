#pragma once
// Packaging (paper §9, Fig. 8): the four chosen generators on one crank shaft, one per layer, each scaled
// to fit an envelope (a generator's input-output angles do not change with scale), with the transmissions
// of §9, and checked over a full crank turn: the crank must turn fully on the assembly branch and the
// transmission angles must stay above a minimum. docs/device.md, "Packaging".
#include <array>
#include <numbers>
#include <optional>
#include <string>

#include "device/branch_following.h"
#include "device/device.h"

namespace sixbar::device {

// A chosen generator as the candidates stage hands it over (docs/generator-file.md).
struct GeneratorDesign {
  Joint joint = Joint::A;
  mechanism::Linkage linkage;
  double phi_start = 0, psi_start = 0;
  trajectory::FourierSeries target;
};

struct PackagingOptions {
  double envelope = 0;               // side of the square each generator sweeps within (motion's units);
                                     // 0: envelope_fraction * l1 of the chain
  double envelope_fraction = 1.0;    // of the humerus l1: the generators sit at the shoulder (Fig. 8)
  double layer_pitch_fraction = 0.25;  // layer spacing along the shaft, as a fraction of the envelope
  double min_transmission = 20 * std::numbers::pi / 180;  // radians; every transmission angle stays in
                                                          // [min, pi - min] over the turn
  int steps = 720;                   // crank angles of the check turn (the follower refines between them)
  FollowOptions follow;
};

// The named presets: "default" (the values above) and "strict" (30 degrees, 1440 steps). Empty for an
// unknown name.
std::optional<PackagingOptions> packaging_preset(const std::string& name);

enum class PackagingFailure {
  kLocks,         // the crank meets a dead point on the assembly branch: it does not turn fully
  kBranchPoint,   // the assembly branch meets another real branch: the linkage may switch at that angle
  kNotPeriodic,   // after one crank turn the linkage is in another configuration (the branch closes later)
  kTransmission,  // a transmission angle leaves [min, pi - min]
};

const char* packaging_failure_name(PackagingFailure kind);

struct PackagingIssue {
  Joint joint = Joint::A;
  PackagingFailure kind = PackagingFailure::kLocks;
  double phi = 0;    // the linkage's crank angle from its assembly configuration
  double theta = 0;  // the machine's crank angle, phi_start + phi, in [0, 2 pi)
  double value = 0;  // kTransmission: the angle reached (radians); kNotPeriodic: psi after the turn

  // "generator B locks at crank angle theta = 1.234 rad (phi = 0.884 from its assembly)", etc.
  std::string describe() const;
};

// What the check turn measured on one generator (angles in radians, lengths in units of |AB| = 1).
struct GeneratorCheck {
  bool crank_fully_rotates = false;
  double transmission_min = 0, transmission_max = 0;  // over mu_G and mu_H, in [0, pi]
  double transmission_worst = 0;        // min over the turn of min(mu, pi - mu)
  double transmission_worst_theta = 0;  // where
  double footprint_width = 0, footprint_height = 0;  // bounding box of every joint over the turn
  std::optional<PackagingIssue> issue;
};

// One crank turn of a generator from its assembly configuration.
GeneratorCheck check_generator(const GeneratorUnit& unit, const PackagingOptions& options = {});

struct Packaging {
  Device device;
  std::array<GeneratorCheck, 4> checks;  // indexed by Joint
  std::optional<PackagingIssue> issue;   // the first failure, in joint order
  double envelope = 0;                   // the envelope used
  bool ok() const { return !issue.has_value(); }
};

// The transmission of paper §9 for a joint: A bevel, B direct, C and D pulleys; 1:1, sign +1 so that the
// joint angle is psi_start + psi(phi).
Transmission paper_transmission(Joint joint);

// Places design[j] (which must drive joint j) on layer j of the shaft, AB along the x-axis, scales it to
// the envelope, and checks it. The device is filled in even when a check fails.
Packaging package_device(const trajectory::Motion& motion, const std::array<GeneratorDesign, 4>& designs,
                         const PackagingOptions& options = {});

}  // namespace sixbar::device
