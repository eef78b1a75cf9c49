#include "device/packaging.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "mechanism/crank_turn.h"

namespace sixbar::device {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kPeriodTolerance = 1e-6;  // radians: psi after one turn equals psi at the start

double machine_angle(const GeneratorUnit& unit, double phi) {
  const double t = std::fmod(unit.phi_start + phi, kTwoPi);
  return t < 0 ? t + kTwoPi : t;
}

PackagingIssue issue_at(const GeneratorUnit& unit, PackagingFailure kind, double phi, double value = 0) {
  return PackagingIssue{unit.joint, kind, phi, machine_angle(unit, phi), value};
}

struct Box {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  void extend(Complex z) {
    x0 = std::min(x0, z.real()), x1 = std::max(x1, z.real());
    y0 = std::min(y0, z.imag()), y1 = std::max(y1, z.imag());
  }
};

}  // namespace

std::optional<PackagingOptions> packaging_preset(const std::string& name) {
  PackagingOptions o;
  if (name == "default") return o;
  if (name == "strict") {
    o.min_transmission = 30 * std::numbers::pi / 180;
    o.steps = 1440;
    return o;
  }
  return std::nullopt;
}

const char* packaging_failure_name(PackagingFailure kind) {
  switch (kind) {
    case PackagingFailure::kLocks: return "locks";
    case PackagingFailure::kBranchPoint: return "branch point";
    case PackagingFailure::kNotPeriodic: return "not periodic";
    case PackagingFailure::kTransmission: break;
  }
  return "transmission angle";
}

std::string PackagingIssue::describe() const {
  char text[240];
  const char g = trajectory::joint_letter(joint);
  switch (kind) {
    case PackagingFailure::kLocks:
      std::snprintf(text, sizeof text, "generator %c locks at crank angle theta = %.6f rad (phi = %.6f from its "
                    "assembly configuration): its crank does not turn fully", g, theta, phi);
      break;
    case PackagingFailure::kBranchPoint:
      std::snprintf(text, sizeof text, "generator %c meets another branch at crank angle theta = %.6f rad "
                    "(phi = %.6f from its assembly configuration)", g, theta, phi);
      break;
    case PackagingFailure::kNotPeriodic:
      std::snprintf(text, sizeof text, "generator %c does not come back to its assembly configuration after "
                    "one crank turn (psi = %.6f rad at theta = %.6f)", g, value, theta);
      break;
    case PackagingFailure::kTransmission:
      std::snprintf(text, sizeof text, "generator %c: transmission angle %.2f deg at crank angle theta = %.6f rad "
                    "(phi = %.6f) is below the minimum", g, value * 180 / std::numbers::pi, theta, phi);
      break;
  }
  return text;
}

GeneratorCheck check_generator(const GeneratorUnit& unit, const PackagingOptions& options) {
  GeneratorCheck check;
  BranchFollower follower(unit.linkage, unit.assembly, options.follow);
  check.transmission_min = std::numbers::pi;
  check.transmission_worst = std::numbers::pi;
  Box box;
  const int steps = std::max(options.steps, 8);
  for (int k = 0; k <= steps; ++k) {
    const double phi = unit.assembly.phi + kTwoPi * k / steps;
    if (!follower.advance_to(phi)) {
      const FollowEvent& e = *follower.event();
      check.issue = issue_at(unit, e.kind == FollowEventKind::kDeadPoint ? PackagingFailure::kLocks
                                                                          : PackagingFailure::kBranchPoint,
                             e.phi - unit.assembly.phi);
      return check;
    }
    const FollowState& s = follower.state();
    const TransmissionAngle mu = transmission_angle(unit.linkage, s.phi, s.configuration);
    check.transmission_min = std::min({check.transmission_min, mu.G, mu.H});
    check.transmission_max = std::max({check.transmission_max, mu.G, mu.H});
    if (mu.worst() < check.transmission_worst) {
      check.transmission_worst = mu.worst();
      check.transmission_worst_theta = machine_angle(unit, s.phi - unit.assembly.phi);
      if (mu.worst() < options.min_transmission && !check.issue)
        check.issue = issue_at(unit, PackagingFailure::kTransmission, s.phi - unit.assembly.phi, mu.worst());
    }
    const auto& c = s.configuration;
    const mechanism::Linkage m = mechanism::moved(unit.linkage, std::polar(1.0, s.phi), c.R, c.S);
    for (Complex z : {mechanism::Linkage::A, mechanism::Linkage::B, m.C, m.D, m.F, m.G, m.H}) box.extend(z);
  }
  check.crank_fully_rotates = true;
  check.footprint_width = box.x1 - box.x0;
  check.footprint_height = box.y1 - box.y0;
  const double back = mechanism::wrap_angle(follower.state().psi - unit.assembly.psi);
  if (std::abs(back) > kPeriodTolerance && !check.issue)
    check.issue = issue_at(unit, PackagingFailure::kNotPeriodic, kTwoPi, follower.state().psi);
  return check;
}

Transmission paper_transmission(Joint joint) {
  switch (joint) {
    case Joint::A: return {TransmissionKind::kBevel, 1, 1};
    case Joint::B: return {TransmissionKind::kDirect, 1, 1};
    case Joint::C:
    case Joint::D: break;
  }
  return {TransmissionKind::kPulley, 1, 1};
}

Packaging package_device(const trajectory::Motion& motion, const std::array<GeneratorDesign, 4>& designs,
                         const PackagingOptions& options) {
  Packaging out;
  out.device.motion = motion;
  out.envelope = options.envelope > 0 ? options.envelope : options.envelope_fraction * motion.chain.l1;
  out.device.crank.layer_pitch = options.layer_pitch_fraction * out.envelope;
  for (Joint j : trajectory::kJoints) {
    const GeneratorDesign& d = designs[static_cast<std::size_t>(j)];
    GeneratorUnit& unit = out.device[j];
    unit.joint = d.joint;
    unit.linkage = d.linkage;
    unit.phi_start = d.phi_start;
    unit.psi_start = d.psi_start;
    unit.target = d.target;
    unit.placement = {0.0, static_cast<int>(j)};
    unit.transmission = paper_transmission(j);
    GeneratorCheck& check = out.checks[static_cast<std::size_t>(j)];
    check = check_generator(unit, options);
    // Scale so the swept bounding box fits the envelope; a generator that failed keeps |AB| = envelope / 2.
    const double size = std::max(check.footprint_width, check.footprint_height);
    unit.scale = check.crank_fully_rotates && size > 0 ? out.envelope / size : out.envelope / 2;
    if (check.issue && !out.issue) out.issue = check.issue;
  }
  return out;
}

}  // namespace sixbar::device
