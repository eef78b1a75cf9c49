// The Stephenson II synthesis system: ns per evaluation of F alone and of F, dF/dx, dF/dp fused, in double
// and double-double; one position analysis (sextic + companion eigenvalues) and one full crank turn.
#include <array>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "mechanism/function_analysis.h"
#include "support/planting.h"
#include "mechanism/synthesis_system.h"
#include "mechanism/uneliminated_system.h"

namespace sixbar::mechanism {
namespace {

struct Point {
  Unknowns x;
  Parameters p;
};

Point random_point() {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  Point pt;
  for (auto& v : pt.x) v = {g(rng), g(rng)};
  for (auto& v : pt.p) v = std::polar(1.0, 3 * g(rng)) + Complex(0.1 * g(rng), 0.1 * g(rng));
  return pt;
}

void BM_EvaluateF(benchmark::State& state) {
  const SynthesisSystem system;
  const Point pt = random_point();
  std::array<Complex, 10> f;
  for (auto _ : state) {
    system.evaluate(pt.x.data(), pt.p.data(), f.data(), nullptr, nullptr);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_EvaluateF);

void BM_EvaluateFused(benchmark::State& state) {
  const SynthesisSystem system;
  const Point pt = random_point();
  std::array<Complex, 10> f;
  std::array<Complex, 100> jx;
  std::array<Complex, 400> jp;
  for (auto _ : state) {
    system.evaluate(pt.x.data(), pt.p.data(), f.data(), jx.data(), jp.data());
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(jx);
    benchmark::DoNotOptimize(jp);
  }
}
BENCHMARK(BM_EvaluateFused);

void BM_EvaluateFJx(benchmark::State& state) {
  const SynthesisSystem system;
  const Point pt = random_point();
  std::array<Complex, 10> f;
  std::array<Complex, 100> jx;
  for (auto _ : state) {
    system.evaluate(pt.x.data(), pt.p.data(), f.data(), jx.data(), nullptr);
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(jx);
  }
}
BENCHMARK(BM_EvaluateFJx);

void BM_EvaluateFusedDoubleDouble(benchmark::State& state) {
  const SynthesisSystem system;
  const Point pt = random_point();
  std::array<homotopy::ComplexDD, 10> x, f;
  std::array<homotopy::ComplexDD, 40> p;
  std::array<homotopy::ComplexDD, 100> jx;
  std::array<homotopy::ComplexDD, 400> jp;
  for (int k = 0; k < 10; ++k) x[k] = pt.x[k];
  for (int l = 0; l < 40; ++l) p[l] = pt.p[l];
  for (auto _ : state) {
    system.evaluate(x.data(), p.data(), f.data(), jx.data(), jp.data());
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(jx);
    benchmark::DoNotOptimize(jp);
  }
}
BENCHMARK(BM_EvaluateFusedDoubleDouble);

void BM_UneliminatedEvaluateFused(benchmark::State& state) {
  const UneliminatedSystem system;
  const Point pt = random_point();
  std::vector<Complex> y = lift_unknowns(pt.x, pt.p), f(70), jy(70 * 70), jp(70 * 40);
  for (auto _ : state) {
    system.evaluate(y.data(), pt.p.data(), f.data(), jy.data(), jp.data());
    benchmark::DoNotOptimize(f.data());
    benchmark::DoNotOptimize(jy.data());
    benchmark::DoNotOptimize(jp.data());
  }
}
BENCHMARK(BM_UneliminatedEvaluateFused);

template <class Solver>
void factor_and_solve(benchmark::State& state, Solver& solver) {
  const UneliminatedSystem system;
  const Point pt = random_point();
  std::vector<Complex> y = lift_unknowns(pt.x, pt.p), f(70), jy(70 * 70), b(70);
  system.evaluate(y.data(), pt.p.data(), f.data(), jy.data(), nullptr);
  for (auto _ : state) {
    b = f;
    benchmark::DoNotOptimize(solver.factor(jy.data()));
    solver.solve(b.data());
    benchmark::DoNotOptimize(b.data());
  }
}

void BM_UneliminatedBlockArrowSolve(benchmark::State& state) {
  BlockArrowSolver<Complex> solver;
  factor_and_solve(state, solver);
}
BENCHMARK(BM_UneliminatedBlockArrowSolve);

void BM_UneliminatedDenseLUSolve(benchmark::State& state) {
  homotopy::DenseLU<Complex> solver(70);
  factor_and_solve(state, solver);
}
BENCHMARK(BM_UneliminatedDenseLUSolve);

void BM_SolvePositions(benchmark::State& state) {
  std::mt19937_64 rng(6);
  const Linkage l = random_linkage(rng);
  double phi = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_positions(l, phi));
    phi += 0.01;
  }
}
BENCHMARK(BM_SolvePositions);

void BM_FullCrankTurnAnalysis(benchmark::State& state) {
  std::mt19937_64 rng(7);
  const auto planted = plant_task(rng);
  for (auto _ : state) benchmark::DoNotOptimize(analyze_function_generator(planted->linkage, &planted->tasks));
}
BENCHMARK(BM_FullCrankTurnAnalysis)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sixbar::mechanism
