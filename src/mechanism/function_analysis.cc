#include "mechanism/function_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <set>

namespace sixbar::mechanism {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// Length of the longest strictly increasing subsequence.
int longest_increasing(const std::vector<double>& v) {
  std::vector<double> tails;
  for (double x : v) {
    auto it = std::lower_bound(tails.begin(), tails.end(), x);
    if (it == tails.end()) tails.push_back(x); else *it = x;
  }
  return int(tails.size());
}

double angle_between(Complex u, Complex v) { return std::abs(std::arg(v / u)); }

// The samples of least and greatest angle between u and v, by a key that decreases with the angle on
// [0, pi] (cos / (|sin| + |cos|), no trigonometry); the angles themselves are taken at those two only.
struct AngleExtremes {
  double key_smallest = -2, key_largest = 2;
  Complex u_smallest, v_smallest, u_largest, v_largest;
  void add(Complex u, Complex v) {
    const Complex w = std::conj(u) * v;
    const double key = w.real() / (std::abs(w.imag()) + std::abs(w.real()));
    if (key > key_smallest) key_smallest = key, u_smallest = u, v_smallest = v;
    if (key < key_largest) key_largest = key, u_largest = u, v_largest = v;
  }
  void into(double* min, double* max) const {
    if (key_smallest > -2) *min = std::min(*min, angle_between(u_smallest, v_smallest));
    if (key_largest < 2) *max = std::max(*max, angle_between(u_largest, v_largest));
  }
};

}  // namespace

double TransmissionAngles::margin() const { return std::min(min, std::numbers::pi - max); }

int ordered_task_count(const std::vector<double>& branch_phi, double period) {
  const std::size_t n = branch_phi.size();
  if (n == 0) return 0;
  int best = 0;
  for (int direction : {1, -1}) {
    if (period <= 0) {
      std::vector<double> v(n);
      for (std::size_t i = 0; i < n; ++i) v[i] = direction * branch_phi[i];
      best = std::max(best, longest_increasing(v));
      continue;
    }
    for (std::size_t m = 0; m < n; ++m) {
      std::vector<double> v(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double d = direction * (branch_phi[i] - branch_phi[m]);
        v[i] = std::fmod(std::fmod(d, period) + period, period);
      }
      // Positions before m in index order can only come after a full turn: drop them.
      std::vector<double> tail(v.begin() + std::ptrdiff_t(m), v.end());
      best = std::max(best, longest_increasing(tail));
    }
  }
  return best;
}

FunctionAnalysis analyze_function_generator(const Linkage& linkage, const TaskPositions* tasks,
                                            const TargetFunction* target, const AnalysisOptions& options) {
  FunctionAnalysis out;
  const PositionOptions& po = options.crank_turn.positions;
  out.turn = trace_crank_turn(linkage, options.crank_turn);
  const BranchLocation initial = locate(out.turn, linkage, 0.0, 0.0, po);
  if (initial.branch >= 0 && initial.psi_error <= options.task_tolerance) out.working_branch = initial.branch;
  out.crank_fully_rotates = out.working_branch >= 0 && out.turn.branches[out.working_branch].closed;
  out.link_length_ratio = link_lengths(linkage).ratio();

  if (out.working_branch >= 0) {
    const Branch& w = out.turn.branches[out.working_branch];
    TransmissionAngles& ta = out.transmission;
    ta.min_G = ta.min_H = std::numbers::pi;
    Footprint& fp = out.footprint;
    fp.x_min = fp.y_min = 1e300;
    fp.x_max = fp.y_max = -1e300;
    auto extend = [&](Complex z) {
      fp.x_min = std::min(fp.x_min, z.real());
      fp.x_max = std::max(fp.x_max, z.real());
      fp.y_min = std::min(fp.y_min, z.imag());
      fp.y_max = std::max(fp.y_max, z.imag());
    };
    extend(Linkage::A);
    extend(Linkage::B);
    AngleExtremes at_G, at_H;
    for (std::size_t k = 0; k < w.phi.size(); ++k) {
      const Configuration& c = w.configurations[k];
      const Linkage m = moved(linkage, std::polar(1.0, w.phi[k]), c.R, c.S);  // paper eq. 27-28
      at_G.add(m.C - m.G, m.D - m.G);
      at_H.add(m.C - m.H, m.F - m.H);
      for (Complex z : {m.C, m.D, m.F, m.G, m.H}) extend(z);
    }
    at_G.into(&ta.min_G, &ta.max_G);
    at_H.into(&ta.min_H, &ta.max_H);
    ta.min = std::min(ta.min_G, ta.min_H);
    ta.max = std::max(ta.max_G, ta.max_H);

    if (target && target->f) {
      const double f0 = target->f(target->phi_start);
      double worst = 0, where = 0;
      for (std::size_t k = 0; k < w.phi.size(); ++k) {
        const double e = std::abs(wrap_angle(w.psi[k] - (target->f(target->phi_start + w.phi[k]) - f0)));
        if (e > worst) worst = e, where = w.phi[k];
      }
      out.structural_error = worst;
      out.structural_error_phi = where;
    }
  }

  if (tasks) {
    std::set<int> circuits;
    for (int j = 0; j < kTaskPositions; ++j) {
      const BranchLocation at = locate(out.turn, linkage, tasks->phi[j], tasks->psi[j], po);
      TaskLocation t;
      t.psi_error = at.branch >= 0 ? at.psi_error : std::numbers::pi;
      t.reached = at.branch >= 0 && at.psi_error <= options.task_tolerance;
      if (t.reached) {
        t.branch = at.branch;
        t.circuit = out.turn.branches[at.branch].circuit;
        t.branch_phi = at.phi;
        circuits.insert(t.circuit);
      } else {
        ++out.defects.unreached;
      }
      out.tasks.push_back(t);
      if (out.working_branch >= 0) {
        const double psi = branch_psi(out.turn, out.working_branch, linkage, tasks->phi[j], po);
        const double e = std::isfinite(psi) ? std::abs(wrap_angle(psi - tasks->psi[j])) : std::numbers::pi;
        out.structural_error_at_tasks = std::max(out.structural_error_at_tasks, e);
      }
    }
    out.defects.circuit = circuits.size() > 1;
    for (int b = 0; b < int(out.turn.branches.size()); ++b) {
      std::vector<double> on_branch;
      for (const auto& t : out.tasks)
        if (t.branch == b) on_branch.push_back(t.branch_phi);
      if (on_branch.empty()) continue;
      const Branch& br = out.turn.branches[b];
      const int k = ordered_task_count(on_branch, br.closed ? kTwoPi * br.turns : 0.0);
      if (k < int(on_branch.size())) out.defects.order = true;
      if (k > out.task_points_reached) {
        out.task_points_reached = k;
        out.task_points_branch = b;
      }
    }
    for (int c : circuits) {
      std::set<int> branches;
      for (const auto& t : out.tasks)
        if (t.circuit == c) branches.insert(t.branch);
      if (branches.size() > 1) out.defects.branch = true;
    }
  }
  return out;
}

std::function<double(double)> output_function(const Linkage& linkage, const FunctionAnalysis& analysis,
                                              const PositionOptions& options) {
  auto turn = std::make_shared<const CrankTurn>(analysis.turn);
  const int branch = analysis.working_branch;
  return [turn, branch, linkage, options](double phi) {
    if (branch < 0) return std::numeric_limits<double>::quiet_NaN();
    return branch_psi(*turn, branch, linkage, phi, options);
  };
}

}  // namespace sixbar::mechanism
