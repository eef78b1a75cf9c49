#include "mechanism/crank_turn.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "mechanism/real_configuration.h"
#include "mechanism/sextic_family.h"
#include "mechanism/stephenson_equations.h"

namespace sixbar::mechanism {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr int kSlots = 6;

using Slots = std::array<Configuration, kSlots>;
using Roots = std::array<Complex, kSlots>;

bool finite(Complex z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }

// Distance on the Riemann sphere, so that roots near S = 0 or at infinity (a degree drop) match sanely.
// (sqrt of norm rather than std::abs: hypot's care for overflow costs a third of the trace.)
double chordal(Complex z, Complex w) {
  const bool zi = !finite(z), wi = !finite(w);
  if (zi && wi) return 0;
  if (zi) return 1 / std::sqrt(1 + std::norm(w));
  if (wi) return 1 / std::sqrt(1 + std::norm(z));
  return std::sqrt(std::norm(z - w) / ((1 + std::norm(z)) * (1 + std::norm(w))));
}

// Configurations are compared on S and R together, so that two branches that cross in psi (the same S,
// different coupler angles) pass through each other instead of swapping.
double configuration_distance(const Configuration& a, const Configuration& b) {
  const double dr = finite(a.R) && finite(b.R) ? chordal(a.R, b.R) : 0.0;
  return chordal(a.S, b.S) + dr;
}

Slots solve_slots(const Linkage& linkage, double phi, const PositionOptions& options) {
  const Positions p = solve_positions(linkage, phi, options);
  Slots s;
  for (int k = 0; k < kSlots; ++k) {
    if (k < p.count) {
      s[k] = p.configurations[k];
    } else {
      s[k] = Configuration{};
      s[k].S = Complex(std::numeric_limits<double>::infinity(), 0);
    }
  }
  return s;
}

// The permutation perm (next slot perm[i] continues slot i) minimizing the total chordal distance.
std::array<int, kSlots> best_matching(const Slots& from, const Slots& to, double* max_move) {
  double cost[kSlots][kSlots];
  for (int i = 0; i < kSlots; ++i)
    for (int k = 0; k < kSlots; ++k) cost[i][k] = configuration_distance(from[i], to[k]);
  std::array<int, kSlots> perm, best;
  // Where every row's nearest column is a different one, that assignment is optimal (the sum of the row
  // minima bounds every permutation's cost from below): no search.
  std::array<bool, kSlots> column_used{};
  bool distinct = true;
  for (int i = 0; i < kSlots && distinct; ++i) {
    int k_min = 0;
    for (int k = 1; k < kSlots; ++k)
      if (cost[i][k] < cost[i][k_min]) k_min = k;
    distinct = !column_used[k_min];
    column_used[k_min] = true;
    best[i] = k_min;
  }
  std::iota(perm.begin(), perm.end(), 0);
  double best_cost = distinct ? -1.0 : std::numeric_limits<double>::infinity();
  if (!distinct) {
    do {
      double c = 0;
      for (int i = 0; i < kSlots && c < best_cost; ++i) c += cost[i][perm[i]];
      if (c < best_cost) {
        best_cost = c;
        best = perm;
      }
    } while (std::next_permutation(perm.begin(), perm.end()));
  }
  // Only moves that involve a real configuration matter: two complex roots trading places changes nothing.
  double worst = 0;
  for (int i = 0; i < kSlots; ++i)
    if (from[i].is_real || to[best[i]].is_real) worst = std::max(worst, cost[i][best[i]]);
  *max_move = worst;
  return best;
}

// The smallest configuration_distance between two roots, one of them real; the chordal scale factors
// 1 / sqrt(1 + |z|^2) are computed once per root rather than once per pair.
double min_separation(const Slots& s) {
  std::array<double, kSlots> scale_S, scale_R;
  std::array<bool, kSlots> plain;  // S and R finite
  for (int i = 0; i < kSlots; ++i) {
    plain[i] = finite(s[i].S) && finite(s[i].R);
    scale_S[i] = plain[i] ? 1 / std::sqrt(1 + std::norm(s[i].S)) : 0.0;
    scale_R[i] = plain[i] ? 1 / std::sqrt(1 + std::norm(s[i].R)) : 0.0;
  }
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kSlots; ++i)
    for (int k = i + 1; k < kSlots; ++k) {
      if (!s[i].is_real && !s[k].is_real) continue;
      const double dik = plain[i] && plain[k]
                             ? std::sqrt(std::norm(s[i].S - s[k].S)) * scale_S[i] * scale_S[k] +
                                   std::sqrt(std::norm(s[i].R - s[k].R)) * scale_R[i] * scale_R[k]
                             : configuration_distance(s[i], s[k]);
      d = std::min(d, dik);
    }
  return d;
}

// A lower bound of min_separation with one square root: chordal_S + chordal_R >= sqrt(chordal_S^2 +
// chordal_R^2), scaled down by 1e-12 against rounding.
double separation_lower_bound(const Slots& s) {
  std::array<double, kSlots> scale_S, scale_R;  // 1 / (1 + |z|^2)
  std::array<bool, kSlots> plain;
  for (int i = 0; i < kSlots; ++i) {
    plain[i] = finite(s[i].S) && finite(s[i].R);
    scale_S[i] = plain[i] ? 1 / (1 + std::norm(s[i].S)) : 0.0;
    scale_R[i] = plain[i] ? 1 / (1 + std::norm(s[i].R)) : 0.0;
  }
  double squared = std::numeric_limits<double>::infinity(), exact = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kSlots; ++i)
    for (int k = i + 1; k < kSlots; ++k) {
      if (!s[i].is_real && !s[k].is_real) continue;
      if (plain[i] && plain[k])
        squared = std::min(squared, std::norm(s[i].S - s[k].S) * scale_S[i] * scale_S[k] +
                                        std::norm(s[i].R - s[k].R) * scale_R[i] * scale_R[k]);
      else
        exact = std::min(exact, configuration_distance(s[i], s[k]));
    }
  return std::min(std::sqrt(squared), exact) * (1 - 1e-12);
}

int real_count(const Slots& s) {
  int n = 0;
  for (const auto& c : s) n += c.is_real ? 1 : 0;
  return n;
}

struct Segment {
  int slot = 0, k0 = 0, k1 = 0;
  int start_tp = -1, end_tp = -1;  // turning point indices
  int next = -1;                   // the segment continuing this one past phi = 2 pi
  bool has_prev = false;
};

struct TurningRecord {
  int interval = 0;  // between samples interval and interval + 1
  int slot_a = 0, slot_b = 0;
};

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

double wrap_angle(double angle) {
  if (angle > -std::numbers::pi && angle <= std::numbers::pi) return angle;  // the common case, exactly
  double a = std::remainder(angle, kTwoPi);
  if (a <= -std::numbers::pi) a += kTwoPi;
  return a;
}

namespace {

// The samples of a crank turn: slot i at phis[k] continues slot i at phis[k - 1].
struct Trace {
  std::vector<double> phis;
  std::vector<Slots> slots;
  std::array<int, kSlots> wrap{};  // slot i at phi = 2 pi is slot wrap[i] at phi = 0
  bool complete = true;
  int solves = 0;
  int continued = 0;  // samples continued by Newton on the loop equations alone (TrackedSolver::light_step)
};

// The reference solver: companion eigenvalues at every crank angle, in no particular order.
struct ReferenceSolver {
  const Linkage& linkage;
  const PositionOptions& options;
  Slots start(double phi) { return solve_slots(linkage, phi, options); }
  Slots solve(double phi, const Roots& /*start*/, bool* in_order) {
    *in_order = false;
    return solve_slots(linkage, phi, options);
  }
  bool light_step(const Trace&, double, int, Slots*) const { return false; }
};

// The tracked solver (CrankTurnMethod::tracked): roots continued from a nearby crank angle, in its order.
class TrackedSolver {
 public:
  TrackedSolver(const Linkage& linkage, const CrankTurnOptions& options)
      : linkage_(linkage), family_(linkage), options_(options) {}

  Slots start(double phi) {
    bool in_order = false;
    return solve(phi, Roots{}, &in_order);
  }

  // Aberth's iteration from `start` keeps its order (*in_order); eigenvalues otherwise.
  Slots solve(double phi, const Roots& start, bool* in_order) {
    const Complex Q = std::polar(1.0, phi);
    const Sextic p = family_.at(Q);
    Roots z = start;
    bool all_finite = true;
    for (int i = 0; i < kSlots; ++i) all_finite = all_finite && finite(z[i]) && z[i] != Complex(0.0);
    double largest = 0;
    for (const Complex& c : p.c) largest = std::max(largest, std::norm(c));
    const double floor = options_.positions.leading_tolerance * options_.positions.leading_tolerance * largest;
    *in_order = all_finite && std::norm(p.c[6]) > floor && std::norm(p.c[0]) > floor &&
                aberth_roots(p, z, 24, 1e-12);  // real roots are then refined on the loop equations
    if (!*in_order) {
      z.fill(Complex(std::numeric_limits<double>::infinity(), 0));
      sextic_roots(p, z, options_.positions);
    }
    return classify(Q, z);
  }

  // A sample without the sextic, where nothing can change before the next full solve. A run of up to
  // light_steps such samples starts after a full one only where every complex root is far from the
  // unit circle and every root pair involving a real one far apart, each by a margin of 4 (light_steps + 1)
  // times its rate of approach over the step: a pair meets like the square root of the crank angle left,
  // so it is 1/2 of its distance over its rate away, and this leaves twice the run. The real
  // configurations are continued by Newton on the loop equations from their linear prediction (the same
  // configurations a full solve gives); the complex roots are the prediction after one Newton step on the
  // sextic, which must move each by less than a tenth of its distance from the circle (they are used only
  // in the distances of the step control).
  bool light_step(const Trace& t, double phi, int since_full, Slots* out) const {
    const std::size_t n = t.slots.size();
    if (n < 2 || since_full >= options_.light_steps) return false;
    const Slots &a = t.slots[n - 2], &b = t.slots[n - 1];
    const double dp = t.phis[n - 1] - t.phis[n - 2], h = phi - t.phis[n - 1];
    if (!(dp > 0) || h > 1.5 * dp) return false;
    constexpr double kFar = 0.05, kOff = 0.02;
    const double times = 4.0 * (options_.light_steps + 1);
    for (int i = 0; i < kSlots; ++i)
      if (!finite(a[i].S) || !finite(b[i].S) || a[i].is_real != b[i].is_real) return false;
    if (since_full == 0) {
      for (int i = 0; i < kSlots; ++i) {
        if (b[i].is_real) continue;
        const double off_b = std::abs(std::sqrt(std::norm(b[i].S)) - 1);
        const double off_a = std::abs(std::sqrt(std::norm(a[i].S)) - 1);
        if (off_b < kOff || off_b < times * std::abs(off_b - off_a) / dp * h) return false;
      }
      for (int i = 0; i < kSlots; ++i)
        for (int k = i + 1; k < kSlots; ++k) {
          if (!b[i].is_real && !b[k].is_real) continue;
          const double d_b = configuration_distance(b[i], b[k]), d_a = configuration_distance(a[i], a[k]);
          if (d_b < kFar || d_b < times * std::abs(d_b - d_a) / dp * h) return false;
        }
    }
    const Complex Q = std::polar(1.0, phi);
    const double w = h / dp;
    const Sextic p = family_.at(Q);
    for (int i = 0; i < kSlots; ++i) {
      const Complex S = b[i].S + w * (b[i].S - a[i].S), R = b[i].R + w * (b[i].R - a[i].R);
      if (!b[i].is_real) {
        // One Newton step on the sextic checks the prediction: a complex root that moved towards the
        // circle faster than predicted shows as a large correction.
        Complex v = p.c[6], dv = 0;
        for (int m = 5; m >= 0; --m) {
          dv = dv * S + v;
          v = v * S + p.c[m];
        }
        const Complex z = S - v / dv;
        const double off_predicted = std::abs(std::sqrt(std::norm(S)) - 1);
        const double off = std::abs(std::sqrt(std::norm(z)) - 1);
        if (!finite(z) || off < kOff || std::norm(z - S) > 0.01 * off_predicted * off_predicted) return false;
        (*out)[i] = Configuration{};
        (*out)[i].S = z;
        (*out)[i].R = R;
        continue;
      }
      Complex Sq = S, Rq = R;  // through three samples where there are three real ones: O(h^3) from it
      if (n >= 3 && t.slots[n - 3][i].is_real) {
        const double p0 = t.phis[n - 3], p1 = t.phis[n - 2], p2 = t.phis[n - 1];
        const double l0 = (phi - p1) * (phi - p2) / ((p0 - p1) * (p0 - p2));
        const double l1 = (phi - p0) * (phi - p2) / ((p1 - p0) * (p1 - p2));
        const double l2 = (phi - p0) * (phi - p1) / ((p2 - p0) * (p2 - p1));
        Sq = l0 * t.slots[n - 3][i].S + l1 * a[i].S + l2 * b[i].S;
        Rq = l0 * t.slots[n - 3][i].R + l1 * a[i].R + l2 * b[i].R;
      }
      const Complex S0 = Sq / std::sqrt(std::norm(Sq)), R0 = Rq / std::sqrt(std::norm(Rq));
      const RealConfigurationResult q = refine_real_configuration(linkage_, Q, S0, R0);
      if (!q.converged || std::norm(q.S - S0) + std::norm(q.R - R0) > 0.01 * kFar * kFar) return false;
      (*out)[i] = real_configuration(linkage_, Q, q.S, q.R);
    }
    for (int i = 0; i < kSlots; ++i)  // two real roots that met or swapped
      for (int k = i + 1; k < kSlots; ++k)
        if ((*out)[i].is_real && (*out)[k].is_real && configuration_distance((*out)[i], (*out)[k]) < kFar) return false;
    return true;
  }

 private:
  // Roots far from |S| = 1 are complex. The others, nearest to the circle first, are refined on the loop
  // equations from each pairing of the two dyads' coupler rotations, best first; a root is real when one
  // converges close to it to a configuration no earlier root took (two roots at a crossing share psi and
  // take the two coupler angles).
  Slots classify(Complex Q, const std::array<Complex, kSlots>& z) const {
    Slots s;
    std::array<int, kSlots> order{};
    std::array<double, kSlots> off{};
    int candidates = 0;
    for (int i = 0; i < kSlots; ++i) {
      s[i] = Configuration{};
      s[i].S = z[i];
      if (!finite(z[i])) {
        s[i].S = Complex(std::numeric_limits<double>::infinity(), 0);
        continue;
      }
      off[i] = std::abs(std::sqrt(std::norm(z[i])) - 1.0);
      if (off[i] <= options_.candidate_tolerance) order[candidates++] = i;
      else s[i] = complex_configuration(Q, z[i]);
    }
    for (int c = 1; c < candidates; ++c)  // insertion sort by distance from the circle
      for (int k = c; k > 0 && off[order[k]] < off[order[k - 1]]; --k) std::swap(order[k], order[k - 1]);
    std::array<Complex, kSlots> taken_S{}, taken_R{};
    int taken = 0;
    for (int c = 0; c < candidates; ++c) {
      const int i = order[c];
      const Complex S0 = z[i] / (1.0 + off[i] * (std::norm(z[i]) > 1 ? 1.0 : -1.0));  // onto the circle
      const double reach = 4 * off[i] + 1e-4;  // how far the refinement may move psi
      const auto r = dyad_rotations(linkage_, Q, S0);
      // The four pairings (one rotation of each dyad), nearest pair first.
      std::array<std::pair<double, Complex>, 4> pairings;
      for (int u = 0; u < 2; ++u)
        for (int v = 0; v < 2; ++v) {
          const Complex mean = r[u] + r[2 + v];
          pairings[2 * u + v] = {std::norm(r[u] - r[2 + v]), mean / std::sqrt(std::norm(mean))};
        }
      for (int m = 1; m < 4; ++m)
        for (int k = m; k > 0 && pairings[k].first < pairings[k - 1].first; --k) std::swap(pairings[k], pairings[k - 1]);
      bool real = false;
      for (const auto& pairing : pairings) {
        if (!std::isfinite(pairing.first) || !finite(pairing.second)) continue;
        const RealConfigurationResult q = refine_real_configuration(linkage_, Q, S0, pairing.second);
        if (!q.converged || std::norm(q.S - S0) > reach * reach) continue;
        bool duplicate = false;
        for (int t = 0; t < taken; ++t)
          duplicate = duplicate || std::norm(q.S - taken_S[t]) + std::norm(q.R - taken_R[t]) < 1e-16;
        if (duplicate) continue;
        taken_S[taken] = q.S;
        taken_R[taken++] = q.R;
        s[i] = real_configuration(linkage_, Q, q.S, q.R);
        real = true;
        break;
      }
      if (!real) s[i] = complex_configuration(Q, z[i]);
    }
    return s;
  }

  // A complex configuration: R = N / Delta (eq. 38) for the matching; T and U are not needed.
  Configuration complex_configuration(Complex Q, Complex S) const {
    const auto e = equation_parts(x_.data(), Q, S, std::conj(Q), 1.0 / S);
    Configuration c;
    c.S = S;
    c.R = e.N / e.Delta;
    return c;
  }

  const Linkage& linkage_;
  const Unknowns x_ = linkage_.unknowns();
  SexticFamily family_;
  const CrankTurnOptions& options_;
};

// Starting roots at phi on the line through the roots of two samples (slot by slot; b's where a root is
// infinite): the continued roots then start O(h^2) rather than O(h) from the new ones.
Roots predict(const Slots& a, double phi_a, const Slots& b, double phi_b, double phi) {
  Roots z;
  const double w = phi_b != phi_a ? (phi - phi_b) / (phi_b - phi_a) : 0.0;
  for (int i = 0; i < kSlots; ++i) {
    z[i] = b[i].S;
    if (finite(a[i].S) && finite(b[i].S)) z[i] += w * (b[i].S - a[i].S);
  }
  return z;
}

// The largest move of a root involving a real configuration when `next` continues `from` slot by slot.
double identity_move(const Slots& from, const Slots& next) {
  double worst = 0;
  for (int i = 0; i < kSlots; ++i) {
    if (!from[i].is_real && !next[i].is_real) continue;
    const Configuration &a = from[i], &b = next[i];
    if (finite(a.S) && finite(b.S) && finite(a.R) && finite(b.R)) {
      // configuration_distance written out with one division.
      const double d = std::sqrt(std::norm(a.S - b.S) / ((1 + std::norm(a.S)) * (1 + std::norm(b.S)))) +
                       std::sqrt(std::norm(a.R - b.R) / ((1 + std::norm(a.R)) * (1 + std::norm(b.R))));
      worst = std::max(worst, d);
    } else {
      worst = std::max(worst, configuration_distance(a, b));
    }
  }
  return worst;
}

// The adaptive grid over [0, 2 pi] (docs/mechanism.md): a step is halved while some root involving a real
// configuration moves more than match_ratio of the smallest distance between roots. Where the solver kept
// the order and that test passes, the order is the least-distance assignment (every root is nearer its own
// continuation than any other), so the 720 permutations are searched only where it fails.
template <class Solver>
Trace sample_turn(Solver& solver, const CrankTurnOptions& options) {
  Trace t;
  t.phis.reserve(std::size_t(2 * options.steps));
  t.slots.reserve(std::size_t(2 * options.steps));
  t.phis.push_back(0.0);
  t.slots.push_back(solver.start(0.0));
  t.solves = 1;
  const double base = kTwoPi / options.steps;
  double h = base;
  // The smallest distance between roots of a sample, one of them real: a cheap lower bound first, the
  // exact value (min_separation) only where a decision is not clear on the bound.
  struct Separation {
    double lower = 0, exact = -1;  // exact < 0: not computed yet
  };
  Separation from_sep{separation_lower_bound(t.slots.back())};
  int since_full = 0;  // light steps since the last full solve
  while (t.phis.back() < kTwoPi) {
    if (t.solves >= options.max_solves) {
      t.complete = false;
      break;
    }
    const double phi = t.phis.back();
    const bool last = phi + h >= kTwoPi - 1e-14;
    const double next_phi = last ? kTwoPi : phi + h;
    bool in_order = false;
    const Slots& from = t.slots.back();
    const std::size_t n = t.slots.size();
    const Roots start = n >= 2 ? predict(t.slots[n - 2], t.phis[n - 2], from, phi, next_phi)
                               : predict(from, phi, from, phi, next_phi);
    Slots next;
    bool light = false;
    if (last) {
      next = t.slots.front();
    } else if (solver.light_step(t, next_phi, since_full, &next)) {
      light = in_order = true;
    } else {
      next = solver.solve(next_phi, start, &in_order);
      ++t.solves;
    }
    Separation next_sep{separation_lower_bound(next)};
    // move > factor * min(separation of from, of next), decided on the bounds where they suffice.
    auto exceeds = [&](double m, double factor) {
      if (m <= factor * std::min(from_sep.lower, next_sep.lower)) return false;
      if (from_sep.exact < 0) from_sep.exact = min_separation(from);
      if (next_sep.exact < 0) next_sep.exact = min_separation(next);
      return m > factor * std::min(from_sep.exact, next_sep.exact);
    };
    double move = in_order ? identity_move(from, next) : 0.0;
    if (light && exceeds(move, 0.8 * options.match_ratio)) {
      // Not clearly accepted: decide on the full roots, as the reference would.
      light = false;
      next = solver.solve(next_phi, start, &in_order);
      ++t.solves;
      next_sep = Separation{separation_lower_bound(next)};
      move = in_order ? identity_move(from, next) : 0.0;
    }
    const bool refine = h > options.min_step;
    std::array<int, kSlots> perm;
    std::iota(perm.begin(), perm.end(), 0);
    if (!in_order || exceeds(move, options.match_ratio)) perm = best_matching(from, next, &move);
    if (exceeds(move, options.match_ratio) && refine) {
      h = std::max(h / 2, options.min_step);
      continue;
    }
    since_full = light ? since_full + 1 : 0;
    t.continued += light ? 1 : 0;
    if (last) t.wrap = perm;
    t.phis.push_back(next_phi);
    t.slots.emplace_back();
    for (int i = 0; i < kSlots; ++i) t.slots.back()[i] = next[perm[i]];
    from_sep = next_sep;
    h = std::min(2 * h, base);
  }
  return t;
}

// Turning points: intervals where the real flags change, located by bisection on the real count.
template <class Solver>
void locate_turning_points(Solver& solver, const CrankTurnOptions& options, Trace& t, CrankTurn& turn,
                           std::vector<TurningRecord>& records) {
  const int L = int(t.phis.size()) - 1;
  const auto& phis = t.phis;
  const auto& slots = t.slots;
  bool in_order = false;
  for (int k = 0; k < L; ++k) {
    std::vector<int> dying, born;
    for (int i = 0; i < kSlots; ++i) {
      if (slots[k][i].is_real && !slots[k + 1][i].is_real) dying.push_back(i);
      if (!slots[k][i].is_real && slots[k + 1][i].is_real) born.push_back(i);
    }
    for (auto* group : {&dying, &born}) {
      const bool real_left = group == &dying;
      const Slots& real_side = real_left ? slots[k] : slots[k + 1];
      while (group->size() >= 2) {
        // Pair the two changing slots nearest to each other on the real side.
        std::size_t ba = 0, bb = 1;
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t u = 0; u < group->size(); ++u)
          for (std::size_t v = u + 1; v < group->size(); ++v) {
            const double d = std::abs(real_side[(*group)[u]].S - real_side[(*group)[v]].S);
            if (d < best) best = d, ba = u, bb = v;
          }
        const int a = (*group)[ba], b = (*group)[bb];
        group->erase(group->begin() + std::ptrdiff_t(bb));
        group->erase(group->begin() + std::ptrdiff_t(ba));
        double lo = phis[k], hi = phis[k + 1];
        const int count_lo = real_count(slots[k]);
        // Past the cap the interval itself stands for the turning point.
        while (hi - lo > options.turning_tolerance && t.solves < options.max_solves) {
          const double mid = 0.5 * (lo + hi);
          ++t.solves;
          const Roots start = predict(slots[k], phis[k], slots[k + 1], phis[k + 1], mid);
          if (real_count(solver.solve(mid, start, &in_order)) == count_lo) lo = mid; else hi = mid;
        }
        const double phi_star = real_left ? lo : hi;
        TurningPoint tp;
        tp.phi = std::fmod(phi_star, kTwoPi);
        // psi: the midpoint of the meeting roots, from the positions at the real side of the interval.
        const Slots at = solver.solve(phi_star, predict(slots[k], phis[k], slots[k + 1], phis[k + 1], phi_star),
                                      &in_order);
        ++t.solves;
        double da = 1e300, db = 1e300;
        Complex sa = real_side[a].S, sb = real_side[b].S;
        for (const Configuration& c : at) {
          if (!c.is_real) continue;
          if (std::abs(c.S - real_side[a].S) < da) da = std::abs(c.S - real_side[a].S), sa = c.S;
          if (std::abs(c.S - real_side[b].S) < db) db = std::abs(c.S - real_side[b].S), sb = c.S;
        }
        tp.psi = std::arg(sa + sb);
        turn.turning_points.push_back(tp);
        records.push_back({k, a, b});
      }
    }
  }
}

CrankTurn assemble_turn(const Linkage& linkage, const Trace& t, CrankTurn turn,
                        const std::vector<TurningRecord>& records);

}  // namespace

CrankTurn trace_crank_turn(const Linkage& linkage, const CrankTurnOptions& options) {
  CrankTurn turn;
  std::vector<TurningRecord> records;
  Trace t;
  if (options.method == CrankTurnMethod::reference) {
    ReferenceSolver solver{linkage, options.positions};
    t = sample_turn(solver, options);
    locate_turning_points(solver, options, t, turn, records);
  } else {
    TrackedSolver solver(linkage, options);
    t = sample_turn(solver, options);
    locate_turning_points(solver, options, t, turn, records);
  }
  turn.status = t.complete ? TraceStatus::complete : TraceStatus::cut_at_max_solves;
  turn.traced_to = t.phis.back();
  turn.samples = t.solves;
  turn.continued = t.continued;
  return assemble_turn(linkage, t, std::move(turn), records);
}

namespace {

// Segments (runs of real samples in one slot) chained into branches, and branches joined into circuits.
CrankTurn assemble_turn(const Linkage& linkage, const Trace& trace, CrankTurn turn,
                        const std::vector<TurningRecord>& records) {
  const auto& phis = trace.phis;
  const auto& slots = trace.slots;
  const auto& wrap = trace.wrap;
  const int L = int(phis.size()) - 1;
  auto record_for = [&](int interval, int slot) {
    for (std::size_t r = 0; r < records.size(); ++r)
      if (records[r].interval == interval && (records[r].slot_a == slot || records[r].slot_b == slot))
        return int(r);
    return -1;
  };

  // Segments: runs of real samples in one slot.
  std::vector<Segment> segments;
  for (int i = 0; i < kSlots; ++i) {
    int k = 0;
    while (k <= L) {
      if (!slots[k][i].is_real) {
        ++k;
        continue;
      }
      Segment s;
      s.slot = i;
      s.k0 = k;
      while (k + 1 <= L && slots[k + 1][i].is_real) ++k;
      s.k1 = k;
      if (s.k0 > 0) s.start_tp = record_for(s.k0 - 1, i);
      if (s.k1 < L) s.end_tp = record_for(s.k1, i);
      segments.push_back(s);
      ++k;
    }
  }
  for (auto& s : segments) {
    if (s.k1 != L || !trace.complete) continue;
    for (std::size_t t = 0; t < segments.size(); ++t)
      if (segments[t].slot == wrap[s.slot] && segments[t].k0 == 0) {
        s.next = int(t);
        segments[t].has_prev = true;
      }
  }

  // Chains of segments are branches: open ones first, then the cycles (closed branches).
  std::vector<bool> used(segments.size(), false);
  auto build = [&](int first, bool cyclic) {
    Branch b;
    std::size_t length = 2;  // the samples of the chain, and its turning points
    for (int u = first, hops = 0; u >= 0 && hops <= int(segments.size()); u = segments[u].next, ++hops) {
      length += std::size_t(segments[u].k1 - segments[u].k0 + 1);
      if (segments[u].next == first) break;
    }
    b.phi.reserve(length);
    b.psi.reserve(length);
    b.configurations.reserve(length);
    double offset = 0;
    int s = first;
    if (!cyclic && segments[s].start_tp >= 0) {
      const TurningPoint& tp = turn.turning_points[segments[s].start_tp];
      b.start_turning_point = segments[s].start_tp;
      b.phi.push_back(tp.phi);  // moved before the first sample below
      b.psi.push_back(tp.psi);
      b.configurations.push_back(configuration_at(linkage, tp.phi, std::polar(1.0, tp.psi), 1.0));
    }
    int end_tp = -1;
    while (true) {
      used[s] = true;
      const Segment& seg = segments[s];
      for (int k = seg.k0; k <= seg.k1; ++k) {
        if (k == 0 && !b.phi.empty() && offset > 0) continue;  // phi = 2 pi repeated as phi = 0
        b.phi.push_back(phis[k] + offset);
        b.psi.push_back(slots[k][seg.slot].psi());
        b.configurations.push_back(slots[k][seg.slot]);
      }
      end_tp = seg.end_tp;
      if (seg.next < 0) break;
      offset += kTwoPi;
      s = seg.next;
      if (s == first) {
        b.closed = true;
        break;
      }
      if (used[s]) break;
    }
    if (b.closed) {
      b.turns = int(std::lround(offset / kTwoPi));
    } else if (end_tp >= 0) {
      const TurningPoint& tp = turn.turning_points[end_tp];
      b.end_turning_point = end_tp;
      double phi_end = tp.phi + offset;
      while (phi_end < b.phi.back()) phi_end += kTwoPi;
      b.phi.push_back(phi_end);
      b.psi.push_back(tp.psi);
      b.configurations.push_back(configuration_at(linkage, tp.phi, std::polar(1.0, tp.psi), 1.0));
    }
    if (b.start_turning_point >= 0) {
      // The turning point sits before the first sample.
      double phi0 = turn.turning_points[b.start_turning_point].phi;
      while (phi0 > b.phi[1]) phi0 -= kTwoPi;
      b.phi[0] = phi0;
    }
    for (std::size_t k = 1; k < b.psi.size(); ++k) b.psi[k] = b.psi[k - 1] + wrap_angle(b.psi[k] - b.psi[k - 1]);
    turn.branches.push_back(std::move(b));
  };
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!used[s] && !segments[s].has_prev) build(int(s), false);
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!used[s]) build(int(s), true);
  // A canonical order, independent of how roots were numbered: by the first crank angle, then (branches
  // born at one turning point) by the first psi past it.
  std::sort(turn.branches.begin(), turn.branches.end(), [](const Branch& u, const Branch& v) {
    if (u.phi.front() != v.phi.front()) return u.phi.front() < v.phi.front();
    return u.psi[std::min<std::size_t>(1, u.psi.size() - 1)] < v.psi[std::min<std::size_t>(1, v.psi.size() - 1)];
  });

  // Circuits: branches sharing a turning point.
  const int nb = int(turn.branches.size());
  std::vector<int> parent(nb);
  std::iota(parent.begin(), parent.end(), 0);
  for (int u = 0; u < nb; ++u)
    for (int v = u + 1; v < nb; ++v) {
      const Branch &a = turn.branches[u], &b = turn.branches[v];
      const int ta[2] = {a.start_turning_point, a.end_turning_point};
      const int tb[2] = {b.start_turning_point, b.end_turning_point};
      for (int x : ta)
        for (int y : tb)
          if (x >= 0 && x == y) parent[find_root(parent, u)] = find_root(parent, v);
    }
  std::vector<int> circuit_of(nb, -1);
  for (int u = 0; u < nb; ++u) {
    const int r = find_root(parent, u);
    if (circuit_of[r] < 0) circuit_of[r] = turn.num_circuits++;
    turn.branches[u].circuit = circuit_of[r];
  }
  return turn;
}

}  // namespace

namespace {

// Index k with phi[k] <= t <= phi[k + 1] on a branch, or -1.
int bracket(const Branch& b, double t) {
  if (b.phi.size() < 2 || t < b.phi.front() || t > b.phi.back()) return -1;
  auto it = std::upper_bound(b.phi.begin(), b.phi.end(), t);
  int k = int(it - b.phi.begin()) - 1;
  return std::clamp(k, 0, int(b.phi.size()) - 2);
}

// The branch's cumulative phi equivalent to phi (mod 2 pi), if the branch covers it; the first such.
bool branch_phi(const Branch& b, double phi, double* t) {
  const double period = b.closed ? kTwoPi * b.turns : kTwoPi;
  double x = b.phi.front() + std::fmod(std::fmod(phi - b.phi.front(), kTwoPi) + kTwoPi, kTwoPi);
  for (; x <= b.phi.back() + 1e-15; x += kTwoPi) {
    if (bracket(b, std::min(x, b.phi.back())) >= 0) {
      *t = std::min(x, b.phi.back());
      return true;
    }
    if (x > b.phi.front() + period) break;
  }
  return false;
}

double interpolate_psi(const Branch& b, double t) {
  const int k = bracket(b, t);
  const double w = (t - b.phi[k]) / std::max(b.phi[k + 1] - b.phi[k], 1e-300);
  return b.psi[k] + w * (b.psi[k + 1] - b.psi[k]);
}

// The real root of the sextic at phi nearest to psi_guess, unwrapped near it; NaN when none.
double exact_psi(const Linkage& linkage, double phi, double psi_guess, const PositionOptions& options) {
  const Positions p = solve_positions(linkage, phi, options);
  double best = std::numeric_limits<double>::quiet_NaN(), best_d = 1e300;
  for (int r = 0; r < p.count; ++r) {
    if (!p.configurations[r].is_real) continue;
    const double d = wrap_angle(p.configurations[r].psi() - psi_guess);
    if (std::abs(d) < best_d) best_d = std::abs(d), best = psi_guess + d;
  }
  return best;
}

// psi of branch b at its cumulative phi t (crank angle phi), unwrapped near psi_guess: Newton on the loop
// equations from the branch's interpolated configuration (real_configuration.h), which stays on the
// branch where another crosses it; the sextic's nearest real root where Newton does not converge close by.
double branch_exact_psi(const Branch& b, double t, const Linkage& linkage, double phi, double psi_guess,
                        const PositionOptions& options) {
  const int k = bracket(b, t);
  if (k >= 0) {
    const double w = (t - b.phi[k]) / std::max(b.phi[k + 1] - b.phi[k], 1e-300);
    const Complex R = b.configurations[k].R + w * (b.configurations[k + 1].R - b.configurations[k].R);
    const Complex Q = std::polar(1.0, phi), S0 = std::polar(1.0, psi_guess);
    if (finite(R) && std::norm(R) > 0) {
      const RealConfigurationResult q = refine_real_configuration(linkage, Q, S0, R / std::sqrt(std::norm(R)), 12);
      const double d = wrap_angle(std::arg(q.S) - psi_guess);
      if (q.converged && std::abs(d) < 1e-3) return psi_guess + d;
    }
  }
  return exact_psi(linkage, phi, psi_guess, options);
}

}  // namespace

BranchLocation locate(const CrankTurn& turn, const Linkage& linkage, double phi, double psi,
                      const PositionOptions& options) {
  BranchLocation out;
  double best = 1e300;
  for (int bi = 0; bi < int(turn.branches.size()); ++bi) {
    const Branch& b = turn.branches[bi];
    const double period = b.closed ? kTwoPi * b.turns : 0;
    double t0 = 0;
    if (!branch_phi(b, phi, &t0)) continue;
    // A closed branch of several turns passes phi once per turn.
    for (double t = t0; t <= b.phi.back() + 1e-15 && (b.closed ? t < b.phi.front() + period : true); t += kTwoPi) {
      if (bracket(b, t) < 0) break;
      const double guess = interpolate_psi(b, t);
      const double d = std::abs(wrap_angle(guess - psi));
      if (d < best) {
        best = d;
        out.branch = bi;
        out.phi = t;
        out.psi = guess;
      }
      if (!b.closed) break;
    }
  }
  if (out.branch < 0) return out;
  const double exact = branch_exact_psi(turn.branches[out.branch], out.phi, linkage, phi, out.psi, options);
  if (std::isfinite(exact)) out.psi = exact;
  out.psi_error = std::abs(wrap_angle(out.psi - psi));
  return out;
}

double branch_psi(const CrankTurn& turn, int branch, const Linkage& linkage, double phi,
                  const PositionOptions& options) {
  const Branch& b = turn.branches.at(std::size_t(branch));
  double t = 0;
  if (!branch_phi(b, phi, &t)) return std::numeric_limits<double>::quiet_NaN();
  const double guess = interpolate_psi(b, t);
  const double exact = branch_exact_psi(b, t, linkage, phi, guess, options);
  return std::isfinite(exact) ? exact : guess;
}

}  // namespace sixbar::mechanism
