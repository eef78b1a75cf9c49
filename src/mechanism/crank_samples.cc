#include "mechanism/crank_samples.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "mechanism/real_configuration.h"
#include "mechanism/stephenson_equations.h"

namespace sixbar::mechanism {

namespace {

// Distance on the Riemann sphere, so that roots near S = 0 or at infinity (a degree drop) match sanely.
// (sqrt of norm rather than std::abs: hypot's care for overflow costs a third of the trace.)
double chordal(Complex z, Complex w) {
  const bool zi = !finite_point(z), wi = !finite_point(w);
  if (zi && wi) return 0;
  if (zi) return 1 / std::sqrt(1 + std::norm(w));
  if (wi) return 1 / std::sqrt(1 + std::norm(z));
  return std::sqrt(std::norm(z - w) / ((1 + std::norm(z)) * (1 + std::norm(w))));
}

}  // namespace

bool finite_point(Complex z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }

// Configurations are compared on S and R together, so that two branches that cross in psi (the same S,
// different coupler angles) pass through each other instead of swapping.
double configuration_distance(const Configuration& a, const Configuration& b) {
  const double dr = finite_point(a.R) && finite_point(b.R) ? chordal(a.R, b.R) : 0.0;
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
    plain[i] = finite_point(s[i].S) && finite_point(s[i].R);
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
    plain[i] = finite_point(s[i].S) && finite_point(s[i].R);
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

int real_slot_count(const Slots& s) {
  int n = 0;
  for (const auto& c : s) n += c.is_real ? 1 : 0;
  return n;
}

// Starting roots at phi on the line through the roots of two samples (slot by slot; b's where a root is
// infinite): the continued roots then start O(h^2) rather than O(h) from the new ones.
Roots predict_roots(const Slots& a, double phi_a, const Slots& b, double phi_b, double phi) {
  Roots z;
  const double w = phi_b != phi_a ? (phi - phi_b) / (phi_b - phi_a) : 0.0;
  for (int i = 0; i < kSlots; ++i) {
    z[i] = b[i].S;
    if (finite_point(a[i].S) && finite_point(b[i].S)) z[i] += w * (b[i].S - a[i].S);
  }
  return z;
}

// The largest move of a root involving a real configuration when `next` continues `from` slot by slot.
double identity_move(const Slots& from, const Slots& next) {
  double worst = 0;
  for (int i = 0; i < kSlots; ++i) {
    if (!from[i].is_real && !next[i].is_real) continue;
    const Configuration &a = from[i], &b = next[i];
    if (finite_point(a.S) && finite_point(b.S) && finite_point(a.R) && finite_point(b.R)) {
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


Slots TrackedSolver::start(double phi) {
  bool in_order = false;
  return solve(phi, Roots{}, &in_order);
}

Slots TrackedSolver::solve(double phi, const Roots& start, bool* in_order) {
  const Complex Q = std::polar(1.0, phi);
  const Sextic p = family_.at(Q);
  Roots z = start;
  bool all_finite = true;
  for (int i = 0; i < kSlots; ++i) all_finite = all_finite && finite_point(z[i]) && z[i] != Complex(0.0);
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

bool TrackedSolver::light_step(const CrankSamples& t, double phi, int since_full, Slots* out) const {
  const std::size_t n = t.slots.size();
  if (n < 2 || since_full >= options_.light_steps) return false;
  const Slots &a = t.slots[n - 2], &b = t.slots[n - 1];
  const double dp = t.phis[n - 1] - t.phis[n - 2], h = phi - t.phis[n - 1];
  if (!(dp > 0) || h > 1.5 * dp) return false;
  constexpr double kFar = 0.05, kOff = 0.02;
  const double times = 4.0 * (options_.light_steps + 1);
  for (int i = 0; i < kSlots; ++i)
    if (!finite_point(a[i].S) || !finite_point(b[i].S) || a[i].is_real != b[i].is_real) return false;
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
  // Lagrange weights at phi through the last 3..kOrder samples, each order computed when first needed.
  constexpr int kOrder = 5;
  std::array<std::array<double, kOrder>, kOrder - 2> lagrange{};
  std::array<bool, kOrder - 2> have{};
  auto weights = [&](int order) -> const std::array<double, kOrder>& {
    if (!have[order - 3]) {
      const double* ph = t.phis.data() + (n - std::size_t(order));
      for (int j = 0; j < order; ++j) {
        double num = 1, den = 1;
        for (int k = 0; k < order; ++k)
          if (k != j) num *= phi - ph[k], den *= ph[j] - ph[k];
        lagrange[order - 3][j] = num / den;
      }
      have[order - 3] = true;
    }
    return lagrange[order - 3];
  };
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
      if (!finite_point(z) || off < kOff || std::norm(z - S) > 0.01 * off_predicted * off_predicted) return false;
      (*out)[i] = Configuration{};
      (*out)[i].S = z;
      (*out)[i].R = R;
      continue;
    }
    // Through the last `order` samples where the slot is real in all of them (Lagrange): O(h^order) from
    // the new root, so that one Newton step mostly suffices.
    int order = 2;
    while (order < kOrder && std::size_t(order) < n && t.slots[n - 1 - std::size_t(order)][i].is_real) ++order;
    Complex Sq = S, Rq = R;
    if (order > 2) {
      Sq = Rq = 0;
      const auto& l = weights(order);
      for (int j = 0; j < order; ++j) {
        const std::size_t m = n - std::size_t(order) + std::size_t(j);
        Sq += l[j] * t.slots[m][i].S;
        Rq += l[j] * t.slots[m][i].R;
      }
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

Slots TrackedSolver::classify(Complex Q, const Roots& z) const {
  Slots s;
  std::array<int, kSlots> order{};
  std::array<double, kSlots> off{};
  int candidates = 0;
  for (int i = 0; i < kSlots; ++i) {
    s[i] = Configuration{};
    s[i].S = z[i];
    if (!finite_point(z[i])) {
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
      if (!std::isfinite(pairing.first) || !finite_point(pairing.second)) continue;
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

Configuration TrackedSolver::complex_configuration(Complex Q, Complex S) const {
  const auto e = equation_parts(x_.data(), Q, S, std::conj(Q), 1.0 / S);
  Configuration c;
  c.S = S;
  c.R = e.N / e.Delta;
  return c;
}

}  // namespace sixbar::mechanism
