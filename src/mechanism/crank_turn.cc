#include "mechanism/crank_turn.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

namespace sixbar::mechanism {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr int kSlots = 6;

using Slots = std::array<Configuration, kSlots>;

// Distance on the Riemann sphere, so that roots near S = 0 or at infinity (a degree drop) match sanely.
double chordal(Complex z, Complex w) {
  const bool zi = !std::isfinite(std::abs(z)), wi = !std::isfinite(std::abs(w));
  if (zi && wi) return 0;
  if (zi) return 1 / std::sqrt(1 + std::norm(w));
  if (wi) return 1 / std::sqrt(1 + std::norm(z));
  return std::abs(z - w) / std::sqrt((1 + std::norm(z)) * (1 + std::norm(w)));
}

// Configurations are compared on S and R together, so that two branches that cross in psi (the same S,
// different coupler angles) pass through each other instead of swapping.
double configuration_distance(const Configuration& a, const Configuration& b) {
  const double dr = std::isfinite(std::abs(a.R)) && std::isfinite(std::abs(b.R)) ? chordal(a.R, b.R) : 0.0;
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
  std::iota(perm.begin(), perm.end(), 0);
  double best_cost = std::numeric_limits<double>::infinity();
  do {
    double c = 0;
    for (int i = 0; i < kSlots && c < best_cost; ++i) c += cost[i][perm[i]];
    if (c < best_cost) {
      best_cost = c;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  // Only moves that involve a real configuration matter: two complex roots trading places changes nothing.
  double worst = 0;
  for (int i = 0; i < kSlots; ++i)
    if (from[i].is_real || to[best[i]].is_real) worst = std::max(worst, cost[i][best[i]]);
  *max_move = worst;
  return best;
}

double min_separation(const Slots& s) {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kSlots; ++i)
    for (int k = i + 1; k < kSlots; ++k) {
      if (!s[i].is_real && !s[k].is_real) continue;
      d = std::min(d, configuration_distance(s[i], s[k]));
    }
  return d;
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
  double a = std::remainder(angle, kTwoPi);
  if (a <= -std::numbers::pi) a += kTwoPi;
  return a;
}

CrankTurn trace_crank_turn(const Linkage& linkage, const CrankTurnOptions& options) {
  const PositionOptions& po = options.positions;
  std::vector<double> phis{0.0};
  std::vector<Slots> slots{solve_slots(linkage, 0.0, po)};
  std::array<int, kSlots> wrap{};  // slot i at phi = 2 pi is slot wrap[i] at phi = 0
  const double base = kTwoPi / options.steps;
  double h = base;
  int solves = 1;
  while (phis.back() < kTwoPi) {
    const double phi = phis.back();
    const bool last = phi + h >= kTwoPi - 1e-14;
    const double next_phi = last ? kTwoPi : phi + h;
    Slots next = last ? slots.front() : solve_slots(linkage, next_phi, po);
    if (!last) ++solves;
    double move = 0;
    const auto perm = best_matching(slots.back(), next, &move);
    const double separation = std::min(min_separation(slots.back()), min_separation(next));
    if (move > options.match_ratio * separation && h > options.min_step) {
      h = std::max(h / 2, options.min_step);
      continue;
    }
    Slots ordered;
    for (int i = 0; i < kSlots; ++i) ordered[i] = next[perm[i]];
    if (last) wrap = perm;
    phis.push_back(next_phi);
    slots.push_back(ordered);
    h = std::min(2 * h, base);
  }
  const int L = int(phis.size()) - 1;

  // Turning points: intervals where the real flags change, located by bisection on the real count.
  CrankTurn turn;
  std::vector<TurningRecord> records;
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
        while (hi - lo > options.turning_tolerance) {
          const double mid = 0.5 * (lo + hi);
          ++solves;
          if (solve_positions(linkage, mid, po).real_count() == count_lo) lo = mid; else hi = mid;
        }
        const double phi_star = real_left ? lo : hi;
        TurningPoint tp;
        tp.phi = std::fmod(phi_star, kTwoPi);
        tp.psi = std::arg(real_side[a].S + real_side[b].S);  // the midpoint of the meeting roots
        // Refine with the sextic at the real side of the bisection interval.
        const Positions at = solve_positions(linkage, phi_star, po);
        ++solves;
        double da = 1e300, db = 1e300;
        Complex sa = real_side[a].S, sb = real_side[b].S;
        for (int r = 0; r < at.count; ++r) {
          if (!at.configurations[r].is_real) continue;
          const Complex s = at.configurations[r].S;
          if (std::abs(s - real_side[a].S) < da) da = std::abs(s - real_side[a].S), sa = s;
          if (std::abs(s - real_side[b].S) < db) db = std::abs(s - real_side[b].S), sb = s;
        }
        tp.psi = std::arg(sa + sb);
        turn.turning_points.push_back(tp);
        records.push_back({k, a, b});
      }
    }
  }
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
    if (s.k1 != L) continue;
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
  turn.samples = solves;
  return turn;
}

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
  const double exact = exact_psi(linkage, phi, out.psi, options);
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
  const double exact = exact_psi(linkage, phi, guess, options);
  return std::isfinite(exact) ? exact : guess;
}

}  // namespace sixbar::mechanism
