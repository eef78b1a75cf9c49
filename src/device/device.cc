#include "device/device.h"

#include <cmath>

#include "mechanism/crank_turn.h"
#include "mechanism/position_analysis.h"

namespace sixbar::device {

namespace {

constexpr double kAssemblyTolerance = 1e-6;  // radians: the assembly psi is a real root of the sextic

std::string generator_item(Joint j, const std::string& field) {
  return std::string("generators.") + trajectory::joint_letter(j) + (field.empty() ? "" : "." + field);
}

bool finite(double x) { return std::isfinite(x); }

std::optional<DeviceIssue> validate_generator(const GeneratorUnit& g, Joint slot) {
  if (g.joint != slot)
    return DeviceIssue{generator_item(slot, "joint"),
                       std::string("drives joint ") + trajectory::joint_letter(g.joint) + ", not " +
                           trajectory::joint_letter(slot)};
  if (!finite(g.scale) || g.scale <= 0 || g.scale > kMaxDeviceLength)
    return DeviceIssue{generator_item(slot, "scale"), "must be a finite length > 0 (at most 1e9), found " +
                                                          std::to_string(g.scale)};
  for (const auto& [name, angle] : {std::pair{"phi_start", g.phi_start}, std::pair{"psi_start", g.psi_start},
                                    std::pair{"assembly.phi", g.assembly.phi}, std::pair{"assembly.psi", g.assembly.psi},
                                    std::pair{"placement.angle", g.placement.angle}})
    if (!finite(angle) || std::abs(angle) > kMaxDeviceAngle)
      return DeviceIssue{generator_item(slot, name), "must be a finite angle within +-1e4 rad"};
  if (!finite(g.transmission.ratio) || g.transmission.ratio <= 0 || g.transmission.ratio > kMaxTransmissionRatio)
    return DeviceIssue{generator_item(slot, "transmission.ratio"),
                       "must be a finite ratio > 0 (at most 1000), found " + std::to_string(g.transmission.ratio)};
  if (g.transmission.sign != 1 && g.transmission.sign != -1)
    return DeviceIssue{generator_item(slot, "transmission.sign"),
                       "must be 1 or -1, found " + std::to_string(g.transmission.sign)};
  if (g.placement.layer < 0)
    return DeviceIssue{generator_item(slot, "placement.layer"), "must be >= 0"};
  const std::string why = mechanism::degeneracy(g.linkage);
  if (!why.empty()) return DeviceIssue{generator_item(slot, "linkage"), "degenerate linkage: " + why};
  const mechanism::Positions p = mechanism::solve_positions(g.linkage, g.assembly.phi);
  bool assembles = false;
  for (int i = 0; i < p.count; ++i) {
    const auto& c = p.configurations[std::size_t(i)];
    if (c.is_real && std::abs(mechanism::wrap_angle(c.psi() - g.assembly.psi)) <= kAssemblyTolerance) assembles = true;
  }
  if (!assembles)
    return DeviceIssue{generator_item(slot, "assembly"), "the linkage has no configuration at (phi, psi) = (" +
                                                             std::to_string(g.assembly.phi) + ", " +
                                                             std::to_string(g.assembly.psi) + ")"};
  return std::nullopt;
}

}  // namespace

const char* transmission_name(TransmissionKind kind) {
  switch (kind) {
    case TransmissionKind::kDirect: return "direct";
    case TransmissionKind::kBevel: return "bevel";
    case TransmissionKind::kPulley: break;
  }
  return "pulley";
}

std::optional<TransmissionKind> transmission_from_name(const std::string& name) {
  for (TransmissionKind k : {TransmissionKind::kDirect, TransmissionKind::kBevel, TransmissionKind::kPulley})
    if (name == transmission_name(k)) return k;
  return std::nullopt;
}

mechanism::Placement GeneratorUnit::world() const {
  return mechanism::Placement{Complex(0, 0), std::polar(scale, placement.angle)};
}

std::optional<DeviceIssue> validate(const Device& device) {
  const kinematics::TrrChain& chain = device.chain();
  for (const auto& [name, l] : {std::pair{"l1", chain.l1}, std::pair{"l2", chain.l2}, std::pair{"l3", chain.l3}})
    if (!finite(l) || l <= 0) return DeviceIssue{std::string("motion.chain.") + name, "must be a finite length > 0"};
  if (!finite(device.crank.layer_pitch) || device.crank.layer_pitch < 0 || device.crank.layer_pitch > kMaxDeviceLength)
    return DeviceIssue{"crank.layer_pitch", "must be a finite length >= 0 (at most 1e9)"};
  for (Joint j : trajectory::kJoints) {
    if (auto issue = validate_generator(device[j], j)) return issue;
    for (Joint k : trajectory::kJoints)
      if (k < j && device[k].placement.layer == device[j].placement.layer)
        return DeviceIssue{generator_item(j, "placement.layer"),
                           std::string("shares layer ") + std::to_string(device[j].placement.layer) +
                               " with generator " + trajectory::joint_letter(k)};
  }
  return std::nullopt;
}

}  // namespace sixbar::device
