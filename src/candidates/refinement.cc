#include "candidates/refinement.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "candidates/rotation_series.h"
#include "concurrency/parallel_for.h"
#include "concurrency/thread_count.h"
#include "mechanism/crank_turn.h"
#include "mechanism/transmission_angle.h"

namespace sixbar::candidates {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr int kParameters = 11;  // re, im of C, D, F, G, H, then phi_start
using Parameters = std::array<double, kParameters>;

Parameters parameters_of(const mechanism::Linkage& L, double phi_start) {
  return {L.C.real(), L.C.imag(), L.D.real(), L.D.imag(), L.F.real(), L.F.imag(),
          L.G.real(), L.G.imag(), L.H.real(), L.H.imag(), phi_start};
}

mechanism::Linkage linkage_of(const Parameters& x) {
  return {{x[0], x[1]}, {x[2], x[3]}, {x[4], x[5]}, {x[6], x[7]}, {x[8], x[9]}};
}

// The target displacement psi must follow at the linkage's crank angle phi, for a given phi_start:
// f(phi_start + phi) - f(phi_start), with f(phi_start) evaluated once.
struct TargetDisplacement {
  const trajectory::FourierSeries& f;
  double phi_start, f0;
  TargetDisplacement(const TaskSpec& spec, double start)
      : f(spec.target), phi_start(start), f0(rotation_series_value(spec.target, start)) {}
  double operator()(double phi) const { return rotation_series_value(f, phi_start + phi) - f0; }
};

// One point of the search: the linkage's analysis over the turn, and at the samples psi - target (rows
// 0..n-1) and a penalty that grows as the transmission margin comes within kCushion of its limit (rows
// n..2n-1), so that the steps slide along that limit instead of stopping at it.
struct Point {
  Parameters x{};
  bool feasible = false;
  mechanism::FunctionAnalysis analysis;
  Eigen::VectorXd residual;
  double structural_error = std::numbers::pi;
};

constexpr double kCushion = 0.02;  // radians

struct Limits {
  double min_margin = 0, max_ratio = 0;
};

// The worst transmission angle's distance from a lock at the configuration (phi, psi) (pi / 2 at best).
double margin_at(const mechanism::Linkage& L, double phi, double psi) {
  const mechanism::Configuration c = mechanism::configuration_at(L, phi, std::polar(1.0, psi));
  return mechanism::transmission_angle(L, phi, c).worst();
}

Point evaluate(const Parameters& x, const TaskSpec& spec, int samples, const Limits& limits) {
  Point p;
  p.x = x;
  const mechanism::Linkage L = linkage_of(x);
  if (!mechanism::degeneracy(L).empty()) return p;
  const double phi_start = x[10];
  const mechanism::TargetFunction target{[&spec](double phi) { return rotation_series_value(spec.target, phi); },
                                        phi_start};
  p.analysis = mechanism::analyze_function_generator(L, nullptr, &target);
  const mechanism::FunctionAnalysis& a = p.analysis;
  p.structural_error = a.structural_error.value_or(std::numbers::pi);
  if (!a.crank_fully_rotates || a.turn.branches[std::size_t(a.working_branch)].turns != 1) return p;
  if (a.transmission.margin() < limits.min_margin) return p;
  if (a.link_length_ratio > limits.max_ratio) return p;
  const TargetDisplacement displacement(spec, phi_start);
  Eigen::VectorXd r(2 * samples);
  for (int i = 0; i < samples; ++i) {
    const double phi = kTwoPi * i / samples;
    const double psi = mechanism::branch_psi(a.turn, a.working_branch, L, phi);
    r[i] = mechanism::wrap_angle(psi - displacement(phi));
    r[samples + i] = std::max(0.0, limits.min_margin + kCushion - margin_at(L, phi, psi));
    if (!std::isfinite(r[i]) || !std::isfinite(r[samples + i])) return p;
  }
  p.residual = std::move(r);
  p.feasible = true;
  return p;
}

// d residual / d x by forward differences (backward where the forward point leaves the feasible set); the
// phi_start column from the target alone, which is all that depends on it (the penalty does not).
Eigen::MatrixXd jacobian(const Point& at, const TaskSpec& spec, int samples, const Limits& limits, int threads) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2 * samples, kParameters);
  concurrency::parallel_for(kParameters - 1, threads, 1, [&](std::size_t first, std::size_t last) {
    for (std::size_t k = first; k < last; ++k) {
      const double h = 1e-7 * std::max(1.0, std::abs(at.x[k]));
      for (double sign : {1.0, -1.0}) {
        Parameters x = at.x;
        x[k] += sign * h;
        const Point q = evaluate(x, spec, samples, limits);
        if (!q.feasible) continue;
        J.col(Eigen::Index(k)) = (q.residual - at.residual) / (sign * h);
        break;
      }
    }
  });
  const double h = 1e-6, s = at.x[10];
  const TargetDisplacement ahead(spec, s + h), behind(spec, s - h);
  for (int i = 0; i < samples; ++i) {
    const double phi = kTwoPi * i / samples;
    J(i, kParameters - 1) = -(ahead(phi) - behind(phi)) / (2 * h);
  }
  return J;
}

double weighted_cost(const Point& p, const Eigen::VectorXd& w) { return (w.array() * p.residual.array().square()).sum(); }

struct Search {
  const TaskSpec& spec;
  const RefinementOptions& options;
  Limits limits;
  int threads = 1;
  Point best;       // the feasible point of least structural error seen
  int iterations = 0;
};

// Levenberg-Marquardt on sum w_i r_i^2 from `current` until it stalls; returns where it stopped.
Point minimize(Search& s, Point current, const Eigen::VectorXd& w) {
  double lambda = 1e-3;
  while (s.iterations < s.options.max_iterations) {
    const Eigen::MatrixXd J = jacobian(current, s.spec, s.options.samples, s.limits, s.threads);
    const Eigen::MatrixXd A = J.transpose() * w.asDiagonal() * J;
    const Eigen::VectorXd g = J.transpose() * (w.array() * current.residual.array()).matrix();
    const double cost = weighted_cost(current, w);
    bool accepted = false;
    for (int tries = 0; tries < 10 && !accepted; ++tries, lambda *= 4) {
      Eigen::MatrixXd M = A;
      M.diagonal() += lambda * A.diagonal() + Eigen::VectorXd::Constant(kParameters, 1e-14 * (1 + A.diagonal().maxCoeff()));
      const Eigen::VectorXd step = M.ldlt().solve(-g);
      Parameters x = current.x;
      for (int k = 0; k < kParameters; ++k) x[std::size_t(k)] += step[k];
      Point trial = evaluate(x, s.spec, s.options.samples, s.limits);
      if (!trial.feasible || !(weighted_cost(trial, w) < cost)) continue;
      accepted = true;
      lambda = std::max(lambda / 12, 1e-9);  // the loop's *= 4 follows: a net third
      ++s.iterations;
      if (trial.structural_error < s.best.structural_error) s.best = trial;
      const bool stalled = cost - weighted_cost(trial, w) <= 1e-6 * cost;  // at round-off, or along a constraint
      current = std::move(trial);
      if (stalled) return current;
    }
    if (!accepted) break;
  }
  return current;
}

// Where psi - target changes sign between samples, found by bisection on psi of the working branch; with
// phi = 0, where both are 0 by construction.
void find_meets(const Point& p, const TaskSpec& spec, int samples, RefinedGenerator* out) {
  const mechanism::Linkage L = linkage_of(p.x);
  const TargetDisplacement displacement(spec, p.x[10]);
  auto error = [&](double phi) {
    const double psi = mechanism::branch_psi(p.analysis.turn, p.analysis.working_branch, L, phi);
    return mechanism::wrap_angle(psi - displacement(phi));
  };
  out->meet_phi = {0.0};
  out->meet_psi = {0.0};
  // The last interval ends at 2 pi, which is phi = 0 again (error 0 there): no crossing to look for.
  for (int i = 1; i + 1 < samples; ++i) {
    double a = kTwoPi * i / samples, b = kTwoPi * (i + 1) / samples, ea = p.residual[i];
    if (!(ea * p.residual[i + 1] < 0)) continue;
    for (int k = 0; k < 60 && b - a > 1e-15; ++k) {
      const double m = 0.5 * (a + b), em = error(m);
      if ((em < 0) == (ea < 0)) a = m, ea = em; else b = m;
    }
    const double phi = 0.5 * (a + b);
    out->meet_phi.push_back(phi);
    out->meet_psi.push_back(displacement(phi));
  }
}

RefinedMetrics metrics_of(const Point& p) {
  RefinedMetrics m;
  const mechanism::FunctionAnalysis& a = p.analysis;
  m.structural_error = p.structural_error;
  m.structural_error_phi = a.structural_error_phi;
  const Eigen::Index n = p.residual.size() / 2;
  m.rms_error = n ? std::sqrt(p.residual.head(n).squaredNorm() / double(n)) : 0.0;
  m.transmission = a.transmission;
  m.link_length_ratio = a.link_length_ratio;
  m.footprint = a.footprint;
  return m;
}

}  // namespace

std::string RefinementOptions::validate() const {
  if (samples < 32 || samples > 100000) return "refinement samples must lie in [32, 100000]";
  if (reweightings < 0 || reweightings > 100) return "refinement reweightings must lie in [0, 100]";
  if (max_iterations < 0 || max_iterations > 100000) return "refinement iterations must lie in [0, 100000]";
  if (!(min_transmission_margin >= 0 && min_transmission_margin < std::numbers::pi / 2))
    return "the refinement's transmission margin must lie in [0, pi/2)";
  if (!(max_link_length_ratio_growth >= 1 && max_link_length_ratio_growth < 1e6))
    return "the refinement's link-length ratio growth must lie in [1, 1e6)";
  if (threads < 0) return "threads must be 0 (all cores) or more";
  return {};
}

double RefinedMetrics::transmission_margin() const { return transmission.margin(); }

RefinedGenerator refine_generator(const mechanism::Linkage& linkage, const TaskSpec& spec,
                                  const RefinementOptions& options) {
  if (const std::string why = options.validate(); !why.empty()) throw std::invalid_argument(why);
  RefinedGenerator out;
  out.linkage = linkage;
  out.phi_start = spec.phi_start;
  out.psi_start = spec.psi_start;
  Limits unbounded{0, 1e300};
  const Point start = evaluate(parameters_of(linkage, spec.phi_start), spec, options.samples, unbounded);
  out.before = out.after = metrics_of(start);
  if (!start.feasible || out.before.transmission_margin() < options.min_transmission_margin) return out;
  Search s{spec, options, {options.min_transmission_margin,
                           options.max_link_length_ratio_growth * start.analysis.link_length_ratio},
           concurrency::resolve_threads(options.threads), start, 0};
  const int n = options.samples;
  Eigen::VectorXd w = Eigen::VectorXd::Ones(2 * n);  // the penalty rows keep weight 1
  Point current = start;
  for (int stage = 0; stage <= options.reweightings && s.iterations < options.max_iterations; ++stage) {
    current = minimize(s, current, w);
    // Lawson: weight grows where the error is large, towards equal error at the extremes.
    const auto error = current.residual.head(n).array().abs();
    const double top = error.maxCoeff();
    if (!(top > 0)) break;
    w.head(n) = (w.head(n).array() * (error / top).max(1e-6)).matrix();
    w.head(n) /= w.head(n).maxCoeff();
  }
  if (!(s.best.structural_error < start.structural_error)) return out;
  out.linkage = linkage_of(s.best.x);
  out.phi_start = s.best.x[10];
  out.psi_start = rotation_series_value(spec.target, out.phi_start);
  out.after = metrics_of(s.best);
  out.iterations = s.iterations;
  find_meets(s.best, spec, options.samples, &out);
  return out;
}

}  // namespace sixbar::candidates
