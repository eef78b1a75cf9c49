#include "device/branch_following.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "mechanism/crank_turn.h"

namespace sixbar::device {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMaxStep = 2 * kPi / 180;  // the prediction is linear: keep steps small enough for it

// Configurations compared on S and R together, so that two branches with the same output angle and
// different coupler angles stay apart (as in mechanism/crank_turn.cc).
double distance(const mechanism::Configuration& a, const mechanism::Configuration& b) {
  const double dr = std::isfinite(std::abs(a.R)) && std::isfinite(std::abs(b.R)) ? std::abs(a.R - b.R) : 0.0;
  return std::abs(a.S - b.S) + dr;
}

}  // namespace

const char* follow_event_name(FollowEventKind kind) {
  return kind == FollowEventKind::kDeadPoint ? "dead point" : "branch point";
}

BranchFollower::BranchFollower(const mechanism::Linkage& linkage, const AssemblyConfiguration& assembly,
                               const FollowOptions& options)
    : linkage_(linkage), options_(options) {
  const mechanism::Positions p = mechanism::solve_positions(linkage, assembly.phi, options.positions);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < p.count; ++i) {
    const auto& c = p.configurations[std::size_t(i)];
    const double e = std::abs(mechanism::wrap_angle(c.psi() - assembly.psi));
    if (c.is_real && e < best) best = e, state_.configuration = c;
  }
  state_.phi = assembly.phi;
  state_.psi = assembly.psi + mechanism::wrap_angle(state_.configuration.psi() - assembly.psi);
  if (!std::isfinite(best)) event_ = FollowEvent{FollowEventKind::kDeadPoint, assembly.phi, assembly.psi};
  last_step_ = kMaxStep;
}

// One trial step of size h: the root nearest the predicted configuration, accepted when it is real and
// much nearer than any other root.
bool BranchFollower::step(double h, FollowState* next) const {
  const double phi = state_.phi + h;
  const mechanism::Positions p = mechanism::solve_positions(linkage_, phi, options_.positions);
  mechanism::Configuration predicted = state_.configuration;
  predicted.S *= std::polar(1.0, slope_ * h);
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < p.count; ++i) {
    const double d = distance(p.configurations[std::size_t(i)], predicted);
    if (d < best_distance) best_distance = d, best = i;
  }
  if (best < 0 || !p.configurations[std::size_t(best)].is_real) return false;
  const mechanism::Configuration& c = p.configurations[std::size_t(best)];
  double separation = std::numeric_limits<double>::infinity();
  for (int i = 0; i < p.count; ++i)
    if (i != best) separation = std::min(separation, distance(p.configurations[std::size_t(i)], c));
  const double moved = distance(c, state_.configuration);
  if (!(moved < options_.match_ratio * separation) || best_distance > options_.match_ratio * separation) {
    return false;
  }
  next->phi = phi;
  next->psi = state_.psi + std::arg(c.S / state_.configuration.S);
  next->configuration = c;
  return true;
}

// At a dead point two real configurations become complex, so fewer real ones remain just past it; at a
// branch point two real configurations cross and as many remain.
FollowEventKind BranchFollower::classify() const {
  constexpr double kProbe = 1e-6;  // radians of crank either side of the stop
  const int before = mechanism::solve_positions(linkage_, state_.phi - kProbe, options_.positions).real_count();
  const int after = mechanism::solve_positions(linkage_, state_.phi + kProbe, options_.positions).real_count();
  return after < before ? FollowEventKind::kDeadPoint : FollowEventKind::kBranchPoint;
}

bool BranchFollower::advance_to(double phi) {
  if (event_) return false;
  while (state_.phi < phi) {
    double h = std::min({2 * last_step_, kMaxStep, phi - state_.phi});
    FollowState next;
    while (!step(h, &next)) {
      h /= 2;
      if (h < options_.min_step) {
        event_ = FollowEvent{classify(), state_.phi, state_.psi};
        return false;
      }
    }
    slope_ = (next.psi - state_.psi) / h;
    // A step cut short by the target angle says nothing about the step size the branch allows.
    if (h < phi - state_.phi || h == kMaxStep) last_step_ = h;
    state_ = next;
  }
  return true;
}

}  // namespace sixbar::device
