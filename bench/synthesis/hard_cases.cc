// Badly conditioned planted cases for planted_case_bench (issue 27, item 2): random linkages drawn from a
// wider box than the project's own planting (tests/support/planting.cc), with task positions on their
// working branch, equally spaced or at random angles, kept when the synthesis Jacobian at the planted
// solution has a condition number in [--min, --max]. One JSON line per case on stdout, in the schema
// planted_case_bench reads, with the condition and the draw that made it; a summary on stderr.
//
// Usage: hard_cases N SEED [--min 1e11] [--max 1e13] [--draws 200000] > cases.jsonl
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

#include <nlohmann/json.hpp>

#include "mechanism/crank_turn.h"
#include "mechanism/function_analysis.h"
#include "mechanism/synthesis_system.h"
#include "mechanism/task_positions.h"

namespace {

using namespace sixbar::mechanism;
constexpr double kTwoPi = 2 * std::numbers::pi;

Linkage wide_linkage(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto in_box = [&](double lo, double hi) { return Complex(lo + (hi - lo) * unit(rng), lo + (hi - lo) * unit(rng)); };
  while (true) {
    Linkage l;
    l.C = std::polar(0.05 + 0.75 * unit(rng), kTwoPi * unit(rng));
    l.D = in_box(-1.5, 2.5);
    l.F = in_box(-1.5, 2.5);
    l.G = in_box(-2.0, 3.0);
    l.H = in_box(-2.0, 3.0);
    if (degeneracy(l, 0.02).empty()) return l;
  }
}

// The 2-norm condition number of the synthesis Jacobian dF/dx at the planted unknowns, rows scaled to unit
// norm and columns by max(1, |x_k|) (the tracker's weighted norm).
double condition(const Linkage& L, const TaskPositions& tasks) {
  const Unknowns x = L.unknowns();
  const Parameters p = task_parameters(tasks);
  std::vector<Complex> f(kNumUnknowns), jx(kNumUnknowns * kNumUnknowns), jp(kNumUnknowns * kNumParameters);
  SynthesisSystem().evaluate(x.data(), p.data(), f.data(), jx.data(), jp.data());
  Eigen::MatrixXcd J(kNumUnknowns, kNumUnknowns);
  for (int i = 0; i < kNumUnknowns; ++i)
    for (int k = 0; k < kNumUnknowns; ++k) J(i, k) = jx[std::size_t(i + kNumUnknowns * k)] * std::max(1.0, std::abs(x[std::size_t(k)]));
  for (int i = 0; i < kNumUnknowns; ++i) J.row(i) /= J.row(i).norm();
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXcd>(J).singularValues();
  return s(0) / s(kNumUnknowns - 1);
}

// Task positions on the working branch: equally spaced over a closed branch, or at random angles of its
// range; false when the branch is too short to hold 11 distinct positions.
bool draw_tasks(const Linkage& L, const FunctionAnalysis& a, bool equal, std::mt19937_64& rng, TaskPositions* tasks) {
  const Branch& w = a.turn.branches[std::size_t(a.working_branch)];
  double lo = 0, hi = kTwoPi;
  if (!w.closed) lo = w.phi.front(), hi = w.phi.back();
  if (hi - lo < 1.0) return false;
  std::vector<double> phi{0.0};
  if (equal && w.closed) {
    for (int j = 1; j < kTaskPositions; ++j) phi.push_back(kTwoPi * j / kTaskPositions);
  } else {
    std::uniform_real_distribution<double> in(lo, hi);
    while (int(phi.size()) < kTaskPositions) {
      const double t = in(rng);
      bool apart = true;
      for (double q : phi) apart = apart && std::abs(t - q) > 0.05 * (hi - lo);
      if (apart) phi.push_back(t);
    }
  }
  for (int j = 0; j < kTaskPositions; ++j) {
    const double psi = branch_psi(a.turn, a.working_branch, L, phi[std::size_t(j)]);
    if (!std::isfinite(psi)) return false;
    tasks->phi[j] = phi[std::size_t(j)];
    tasks->psi[j] = psi;
  }
  tasks->phi[0] = tasks->psi[0] = 0;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: hard_cases N SEED [--min 1e11] [--max 1e13] [--draws 200000] > cases.jsonl\n");
    return 2;
  }
  const int wanted = std::atoi(argv[1]);
  std::mt19937_64 rng(std::strtoull(argv[2], nullptr, 10));
  double lo = 1e11, hi = 1e13;
  long draws = 200000;
  for (int i = 3; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--min")) lo = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--max")) hi = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--draws")) draws = std::atol(argv[i + 1]);
  }
  int found = 0;
  long drawn = 0, with_branch = 0;
  std::vector<long> decades(20, 0);
  while (found < wanted && drawn < draws) {
    ++drawn;
    const Linkage L = wide_linkage(rng);
    const FunctionAnalysis a = analyze_function_generator(L);
    if (a.working_branch < 0) continue;
    const bool equal = drawn % 2 == 0;
    TaskPositions tasks;
    if (!draw_tasks(L, a, equal, rng, &tasks)) continue;
    ++with_branch;
    const double c = condition(L, tasks);
    if (!std::isfinite(c)) continue;
    ++decades[std::size_t(std::clamp(int(std::log10(c)), 0, 19))];
    if (c < lo || c > hi) continue;
    if (relative_residual(L.unknowns(), task_parameters(tasks)) > 1e-10) continue;
    ++found;
    auto point = [](Complex z) { return nlohmann::json::array({z.real(), z.imag()}); };
    nlohmann::json line = {{"linkage", {{"C", point(L.C)}, {"D", point(L.D)}, {"F", point(L.F)}, {"G", point(L.G)}, {"H", point(L.H)}}},
                           {"phi", tasks.phi}, {"psi", tasks.psi}, {"condition", c}, {"draw", drawn},
                           {"spacing", equal && a.turn.branches[std::size_t(a.working_branch)].closed ? "equal" : "random"},
                           {"fully_rotating", a.crank_fully_rotates}};
    std::printf("%s\n", line.dump(-1, ' ', false, nlohmann::json::error_handler_t::strict).c_str());
    std::fflush(stdout);
  }
  std::fprintf(stderr, "%d cases in [%.0e, %.0e] from %ld draws (%ld with task positions on a branch); condition decades:",
               found, lo, hi, drawn, with_branch);
  for (int d = 0; d < 20; ++d)
    if (decades[std::size_t(d)]) std::fprintf(stderr, " 1e%d: %ld", d, decades[std::size_t(d)]);
  std::fprintf(stderr, "\n");
  return found == wanted ? 0 : 1;
}
