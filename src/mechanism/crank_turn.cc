#include "mechanism/crank_turn.h"

#include "mechanism/crank_samples.h"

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

// The adaptive grid over [0, 2 pi] (docs/mechanism.md): a step is halved while some root involving a real
// configuration moves more than match_ratio of the smallest distance between roots. Where the solver kept
// the order and that test passes, the order is the least-distance assignment (every root is nearer its own
// continuation than any other), so the 720 permutations are searched only where it fails.
CrankSamples sample_turn(PositionSolver& solver, const CrankTurnOptions& options) {
  CrankSamples t;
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
    const Roots start = n >= 2 ? predict_roots(t.slots[n - 2], t.phis[n - 2], from, phi, next_phi)
                               : predict_roots(from, phi, from, phi, next_phi);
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
void locate_turning_points(PositionSolver& solver, const CrankTurnOptions& options, CrankSamples& t, CrankTurn& turn,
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
        const int count_lo = real_slot_count(slots[k]);
        // Past the cap the interval itself stands for the turning point.
        while (hi - lo > options.turning_tolerance && t.solves < options.max_solves) {
          const double mid = 0.5 * (lo + hi);
          ++t.solves;
          const Roots start = predict_roots(slots[k], phis[k], slots[k + 1], phis[k + 1], mid);
          if (real_slot_count(solver.solve(mid, start, &in_order)) == count_lo) lo = mid; else hi = mid;
        }
        const double phi_star = real_left ? lo : hi;
        TurningPoint tp;
        tp.phi = std::fmod(phi_star, kTwoPi);
        // psi: the midpoint of the meeting roots, from the positions at the real side of the interval.
        const Slots at = solver.solve(phi_star, predict_roots(slots[k], phis[k], slots[k + 1], phis[k + 1], phi_star),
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

CrankTurn assemble_turn(const Linkage& linkage, const CrankSamples& t, CrankTurn turn,
                        const std::vector<TurningRecord>& records);

}  // namespace

CrankTurn trace_crank_turn(const Linkage& linkage, const CrankTurnOptions& options) {
  CrankTurn turn;
  std::vector<TurningRecord> records;
  CrankSamples t;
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

// Segments: runs of real samples in one slot, each with the turning points at its ends and, on a complete
// trace, the segment that continues it past phi = 2 pi.
std::vector<Segment> find_segments(const CrankSamples& trace, const std::vector<TurningRecord>& records) {
  const auto& slots = trace.slots;
  const int L = int(trace.phis.size()) - 1;
  auto record_for = [&](int interval, int slot) {
    for (std::size_t r = 0; r < records.size(); ++r)
      if (records[r].interval == interval && (records[r].slot_a == slot || records[r].slot_b == slot))
        return int(r);
    return -1;
  };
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
      if (segments[t].slot == trace.wrap[s.slot] && segments[t].k0 == 0) {
        s.next = int(t);
        segments[t].has_prev = true;
      }
  }
  return segments;
}

// The samples a chain of segments from `first` holds, and its turning points (for reserving).
std::size_t chain_length(const std::vector<Segment>& segments, int first) {
  std::size_t length = 2;
  for (int u = first, hops = 0; u >= 0 && hops <= int(segments.size()); u = segments[u].next, ++hops) {
    length += std::size_t(segments[u].k1 - segments[u].k0 + 1);
    if (segments[u].next == first) break;
  }
  return length;
}

// The point of a branch at a turning point (its crank angle phi moved by the caller).
void push_turning_point(Branch& b, const Linkage& linkage, const TurningPoint& tp, double phi) {
  b.phi.push_back(phi);
  b.psi.push_back(tp.psi);
  b.configurations.push_back(configuration_at(linkage, tp.phi, std::polar(1.0, tp.psi), 1.0));
}

// The branch of the chain of segments from `first` (marked used), closed when the chain returns to it,
// with its end turning points; psi unwrapped along it.
Branch build_branch(const Linkage& linkage, const CrankSamples& trace, const CrankTurn& turn,
                    const std::vector<Segment>& segments, std::vector<bool>& used, int first, bool cyclic) {
  Branch b;
  const std::size_t length = chain_length(segments, first);
  b.phi.reserve(length);
  b.psi.reserve(length);
  b.configurations.reserve(length);
  double offset = 0;
  int s = first;
  if (!cyclic && segments[s].start_tp >= 0) {
    b.start_turning_point = segments[s].start_tp;
    const TurningPoint& tp = turn.turning_points[segments[s].start_tp];
    push_turning_point(b, linkage, tp, tp.phi);  // moved before the first sample below
  }
  int end_tp = -1;
  while (true) {
    used[s] = true;
    const Segment& seg = segments[s];
    for (int k = seg.k0; k <= seg.k1; ++k) {
      if (k == 0 && !b.phi.empty() && offset > 0) continue;  // phi = 2 pi repeated as phi = 0
      b.phi.push_back(trace.phis[k] + offset);
      b.psi.push_back(trace.slots[k][seg.slot].psi());
      b.configurations.push_back(trace.slots[k][seg.slot]);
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
    push_turning_point(b, linkage, tp, phi_end);
  }
  if (b.start_turning_point >= 0) {
    // The turning point sits before the first sample.
    double phi0 = turn.turning_points[b.start_turning_point].phi;
    while (phi0 > b.phi[1]) phi0 -= kTwoPi;
    b.phi[0] = phi0;
  }
  for (std::size_t k = 1; k < b.psi.size(); ++k) b.psi[k] = b.psi[k - 1] + wrap_angle(b.psi[k] - b.psi[k - 1]);
  return b;
}

// Circuits: branches sharing a turning point, numbered in branch order.
void join_circuits(CrankTurn& turn) {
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
}

// Segments (runs of real samples in one slot) chained into branches, and branches joined into circuits.
CrankTurn assemble_turn(const Linkage& linkage, const CrankSamples& trace, CrankTurn turn,
                        const std::vector<TurningRecord>& records) {
  const std::vector<Segment> segments = find_segments(trace, records);
  // Chains of segments are branches: open ones first, then the cycles (closed branches).
  std::vector<bool> used(segments.size(), false);
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!used[s] && !segments[s].has_prev)
      turn.branches.push_back(build_branch(linkage, trace, turn, segments, used, int(s), false));
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!used[s]) turn.branches.push_back(build_branch(linkage, trace, turn, segments, used, int(s), true));
  // A canonical order, independent of how roots were numbered: by the first crank angle, then (branches
  // born at one turning point) by the first psi past it.
  std::sort(turn.branches.begin(), turn.branches.end(), [](const Branch& u, const Branch& v) {
    if (u.phi.front() != v.phi.front()) return u.phi.front() < v.phi.front();
    return u.psi[std::min<std::size_t>(1, u.psi.size() - 1)] < v.psi[std::min<std::size_t>(1, v.psi.size() - 1)];
  });
  join_circuits(turn);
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
    if (finite_point(R) && std::norm(R) > 0) {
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
