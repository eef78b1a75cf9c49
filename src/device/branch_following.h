#pragma once
// Following one Stephenson II generator along its assembly branch while the crank turns forward: a
// continuation over the roots of the position sextic that accepts a step only when the tracked
// configuration is unambiguous, halving the step otherwise, so it never jumps to another branch. Where it
// cannot go on it stops with a typed event (docs/device.md, "Simulation").
#include <optional>

#include "device/device.h"
#include "mechanism/position_analysis.h"
#include "mechanism/transmission_angle.h"

namespace sixbar::device {

struct FollowOptions {
  double match_ratio = 0.25;  // accept when the tracked root moved less than this fraction of its distance
                              // to the nearest other root
  double min_step = 1e-10;    // radians of crank; below it the follower stops with an event
  mechanism::PositionOptions positions;
};

enum class FollowEventKind {
  kDeadPoint,    // the tracked configuration meets another and both become complex: the crank locks
  kBranchPoint,  // two real configurations meet and cross: which one the linkage takes is undetermined
};

const char* follow_event_name(FollowEventKind kind);  // "dead point", "branch point"

struct FollowEvent {
  FollowEventKind kind = FollowEventKind::kDeadPoint;
  double phi = 0;  // the linkage's crank angle (cumulative from the assembly configuration) where it stopped
  double psi = 0;  // the output angle there (unwrapped)
};

// The transmission angles of one configuration (mechanism/transmission_angle.h), as the device names them.
using mechanism::TransmissionAngle;
using mechanism::transmission_angle;

struct FollowState {
  double phi = 0;  // cumulative crank angle
  double psi = 0;  // output rotation, unwrapped (continuous)
  mechanism::Configuration configuration;
};

class BranchFollower {
 public:
  // Starts at the assembly configuration: the real root of the sextic at assembly.phi nearest assembly.psi.
  BranchFollower(const mechanism::Linkage& linkage, const AssemblyConfiguration& assembly,
                 const FollowOptions& options = {});

  // Turns the crank forward to `phi` (not below the current angle). False when it stopped at an event first;
  // then state() is the last configuration reached and event() says why.
  bool advance_to(double phi);

  const FollowState& state() const { return state_; }
  const std::optional<FollowEvent>& event() const { return event_; }

 private:
  bool step(double h, FollowState* next) const;
  FollowEventKind classify() const;

  mechanism::Linkage linkage_;
  FollowOptions options_;
  FollowState state_;
  double slope_ = 0;     // dpsi/dphi of the last accepted step, for the prediction
  double last_step_ = 0;  // the last accepted step, to start the next one from
  std::optional<FollowEvent> event_;
};

}  // namespace sixbar::device
