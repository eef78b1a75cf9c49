// Eliminated (10 unknowns, degree 8) against uneliminated (70 quadratics, eq. 27-34) on identical parameter
// homotopies (docs/equations.md §7, "Formulation is a measured choice"): each path starts from a planted generic
// solution (x_i, p_i) and goes to the same target with the same gamma in both formulations. The
// uneliminated form is tracked with the block-arrow Schur solver and, for reference, with dense LU.
// Prints paths, successes, mean steps, microseconds per path and how often both formulations end at the
// same point.
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <random>
#include <vector>

#include "homotopy/parameter_homotopy.h"
#include "homotopy/tracker.h"
#include "support/planting.h"
#include "mechanism/synthesis_system.h"
#include "mechanism/uneliminated_system.h"

namespace {

using namespace sixbar;
using mechanism::Complex;

struct Start {
  mechanism::Unknowns x;
  mechanism::Parameters p;
};

// x random, Q_j, S_j, Qb_j random near the unit circle, Sb_j solving E_j (a cubic in Sb_j) by Newton.
bool planted_start(std::mt19937_64& rng, Start* s) {
  std::normal_distribution<double> g;
  auto z = [&](double scale) { return Complex(scale * g(rng), scale * g(rng)); };
  for (auto& v : s->x) v = z(1.0);
  const mechanism::SynthesisSystem system;
  for (int j = 1; j <= mechanism::kPositions; ++j) {
    s->p[mechanism::index_Q(j)] = std::polar(1.0, 3 * g(rng)) + z(0.1);
    s->p[mechanism::index_S(j)] = std::polar(1.0, 3 * g(rng)) + z(0.1);
    s->p[mechanism::index_Qb(j)] = 1.0 / s->p[mechanism::index_Q(j)] + z(0.1);
    s->p[mechanism::index_Sb(j)] = 1.0 / s->p[mechanism::index_S(j)];
  }
  std::array<Complex, 10> f;
  std::array<Complex, 400> jp;
  for (int it = 0; it < 50; ++it) {
    system.evaluate(s->x.data(), s->p.data(), f.data(), nullptr, jp.data());
    double worst = 0;
    for (int j = 1; j <= mechanism::kPositions; ++j) {
      const int l = mechanism::index_Sb(j);
      s->p[l] -= f[j - 1] / jp[(j - 1) + 10 * l];
      worst = std::max(worst, std::abs(f[j - 1]));
    }
    if (worst < 1e-13) return mechanism::relative_residual(s->x, s->p) < 1e-12;
  }
  return false;
}

struct Tally {
  int paths = 0, success = 0;
  std::map<std::string, int> codes;
  long steps = 0;
  double seconds = 0;
};

void report(const char* name, const Tally& t) {
  std::printf("  %-34s %5d %8d %10.1f %12.1f  ", name, t.paths, t.success, double(t.steps) / std::max(1, t.paths),
              1e6 * t.seconds / std::max(1, t.paths));
  for (const auto& [code, count] : t.codes) std::printf(" %s %d", code.c_str(), count);
  std::printf("\n");
}

void run(const char* title, const mechanism::Parameters& target, const std::vector<Start>& starts) {
  const mechanism::SynthesisSystem eliminated;
  const mechanism::UneliminatedSystem uneliminated;
  const Complex gamma = std::polar(1.0, 0.8137);
  const std::vector<Complex> p_target(target.begin(), target.end());
  Tally te, tb, td;
  int same = 0, both = 0;
  for (const Start& s : starts) {
    const std::vector<Complex> p_start(s.p.begin(), s.p.end());
    homotopy::ParameterHomotopy he(eliminated, p_start, p_target, gamma);
    homotopy::ParameterHomotopy hb(uneliminated, p_start, p_target, gamma);
    hb.set_linear_solver_factory(
        [](int) { return std::make_unique<mechanism::BlockArrowSolver<Complex>>(); },
        [](int) { return std::make_unique<mechanism::BlockArrowSolver<homotopy::ComplexDD>>(); });
    homotopy::ParameterHomotopy hd(uneliminated, p_start, p_target, gamma);
    const std::vector<Complex> y = mechanism::lift_unknowns(s.x, s.p);
    auto track = [](const homotopy::Homotopy& h, const Complex* x0, Tally& t) {
      homotopy::Tracker tracker(h);
      const auto t0 = std::chrono::steady_clock::now();
      homotopy::PathResult r = tracker.track(x0);
      t.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++t.paths;
      t.steps += r.steps + r.rejected_steps;
      if (homotopy::is_success(r.code)) ++t.success;
      ++t.codes[homotopy::to_string(r.code)];
      return r;
    };
    const homotopy::PathResult re = track(he, s.x.data(), te);
    const homotopy::PathResult rb = track(hb, y.data(), tb);
    track(hd, y.data(), td);
    if (homotopy::is_success(re.code) && homotopy::is_success(rb.code)) {
      ++both;
      double d = 0;
      for (int k = 0; k < 10; ++k) d = std::max(d, std::abs(re.x[k] - rb.x[k]) / (1 + std::abs(re.x[k])));
      same += d < 1e-6 ? 1 : 0;
    }
  }
  std::printf("%s\n  %-34s %5s %8s %10s %12s\n", title, "formulation", "paths", "success", "steps/path", "us/path");
  report("eliminated (10 unknowns, deg 8)", te);
  report("uneliminated, block-arrow Schur", tb);
  report("uneliminated, dense LU", td);
  std::printf("  both succeeded on %d paths; same endpoint on %d of them\n\n", both, same);
}

}  // namespace

int main(int argc, char** argv) {
  const int paths = argc > 1 ? std::atoi(argv[1]) : 40;
  std::mt19937_64 rng(2015);
  std::vector<Start> starts;
  while (int(starts.size()) < paths) {
    Start s;
    if (planted_start(rng, &s)) starts.push_back(s);
  }
  Start generic;
  while (!planted_start(rng, &generic)) {
  }
  run("generic complex target (a planted generic parameter point)", generic.p, starts);
  const auto planted = mechanism::plant_task(rng);
  if (planted) run("real task (11 positions of a planted fully rotating linkage)", mechanism::task_parameters(planted->tasks), starts);
  return 0;
}
