#include "candidates/task_selection.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sixbar::candidates {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr int kN = mechanism::kTaskPositions;

// Crank angles at equal arc length along (phi, f(phi)) over one turn from phi_start, by the trapezoid rule
// on a fine grid and inverse interpolation of the cumulative length.
std::vector<double> arclength_angles(const trajectory::FourierSeries& f, double phi_start) {
  constexpr int kGrid = 4096;
  std::vector<double> s(kGrid + 1, 0.0);
  auto speed = [&](double phi) { return std::hypot(1.0, f.derivative(phi_start + phi)); };
  const double h = kTwoPi / kGrid;
  for (int i = 1; i <= kGrid; ++i) s[i] = s[i - 1] + 0.5 * h * (speed((i - 1) * h) + speed(i * h));
  std::vector<double> phi(kN, 0.0);
  for (int j = 1; j < kN; ++j) {
    const double target = s[kGrid] * j / kN;
    const auto it = std::lower_bound(s.begin(), s.end(), target);
    const auto i = static_cast<int>(it - s.begin());
    const double w = (target - s[i - 1]) / (s[i] - s[i - 1]);
    phi[j] = (i - 1 + w) * h;
  }
  return phi;
}

}  // namespace

const char* spacing_name(Spacing spacing) {
  switch (spacing) {
    case Spacing::equal: return "equal";
    case Spacing::arclength: return "arclength";
    case Spacing::explicit_list: break;
  }
  return "explicit";
}

Spacing parse_spacing(const std::string& name) {
  if (name == "equal") return Spacing::equal;
  if (name == "arclength") return Spacing::arclength;
  throw std::invalid_argument("expected equal or arclength, found '" + name + "'");
}

std::string TaskSelection::validate() const {
  if (!std::isfinite(phi_start)) return "phi_start is not finite";
  if (spacing != Spacing::explicit_list) {
    if (!phi.empty()) return "crank angles are given only with the explicit spacing";
    return {};
  }
  if (phi.size() != kN) return "expected 11 crank angles, found " + std::to_string(phi.size());
  if (phi[0] != 0) return "the first crank angle must be 0 (angles are measured from phi_start)";
  for (std::size_t j = 1; j < phi.size(); ++j) {
    if (!std::isfinite(phi[j])) return "crank angle " + std::to_string(j) + " is not finite";
    if (phi[j] <= phi[j - 1] + 1e-9)
      return "crank angles must increase: angle " + std::to_string(j) + " is not above angle " + std::to_string(j - 1);
  }
  if (phi.back() >= kTwoPi - 1e-9) return "crank angles must stay within one turn (below 2 pi)";
  return {};
}

std::vector<double> task_angles(const trajectory::FourierSeries& f, const TaskSelection& selection) {
  switch (selection.spacing) {
    case Spacing::equal: {
      std::vector<double> phi(kN);
      for (int j = 0; j < kN; ++j) phi[j] = kTwoPi * j / kN;
      return phi;
    }
    case Spacing::arclength: return arclength_angles(f, selection.phi_start);
    case Spacing::explicit_list: break;
  }
  return selection.phi;
}

TaskSpec choose_task_positions(trajectory::Joint joint, const trajectory::FourierSeries& f,
                               const TaskSelection& selection) {
  if (const std::string why = selection.validate(); !why.empty()) throw std::invalid_argument(why);
  TaskSpec spec;
  spec.joint = joint;
  spec.target = f;
  spec.phi_start = selection.phi_start;
  spec.psi_start = f.value(selection.phi_start);
  const std::vector<double> phi = task_angles(f, selection);
  for (int j = 0; j < kN; ++j) {
    spec.tasks.phi[j] = phi[j];
    spec.tasks.psi[j] = j == 0 ? 0.0 : spec.target_displacement(phi[j]);
  }
  return spec;
}

double task_target_mismatch(const TaskSpec& spec) {
  double worst = 0;
  for (int j = 0; j < kN; ++j)
    worst = std::max(worst, std::abs(spec.tasks.psi[j] - spec.target_displacement(spec.tasks.phi[j])));
  return worst;
}

}  // namespace sixbar::candidates
