// Throughput of the candidates stage (docs/candidates.md): design candidates analysed per second.
//   candidates_bench [COUNT [THREADS]]                 random linkages against a planted task and target
//   candidates_bench --synthesis DIR --tasks TASKS.json [THREADS]   a real synthesis (linkages.csv)
// Prints the candidates, the seconds and the rate for the given thread count and for one thread.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "candidates/evaluation.h"
#include "io/linkages_csv.h"
#include "io/task_spec_file.h"
#include "mechanism/planting.h"
#include "trajectory/fourier_fit.h"

namespace {

using namespace sixbar;

candidates::TaskSpec planted_spec(std::vector<mechanism::Linkage>* linkages, int count) {
  std::mt19937_64 rng(2026);
  const auto planted = mechanism::plant_task(rng);
  const auto psi = mechanism::output_function(planted->linkage, planted->analysis);
  std::vector<double> phi(512), value(512);
  for (int k = 0; k < 512; ++k) value[k] = psi(phi[k] = 2 * std::numbers::pi * k / 512);
  candidates::TaskSpec spec;
  spec.target = trajectory::fit_fourier_series(phi, value, 40, trajectory::FourierConvention::kPeriodic).series;
  spec.psi_start = spec.target.value(0);
  spec.tasks = planted->tasks;
  linkages->push_back(planted->linkage);
  while (static_cast<int>(linkages->size()) < count) linkages->push_back(mechanism::random_linkage(rng));
  return spec;
}

double run(const std::vector<mechanism::Linkage>& linkages, const candidates::TaskSpec& spec, int threads,
           std::size_t* candidates_out) {
  candidates::EvaluationOptions o;
  o.batch.threads = threads;
  const auto start = std::chrono::steady_clock::now();
  const candidates::Evaluation e = candidates::evaluate_candidates(linkages, spec, o);
  *candidates_out = e.set.candidates.size();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<mechanism::Linkage> linkages;
  candidates::TaskSpec spec;
  int threads = 2;
  if (argc >= 5 && std::strcmp(argv[1], "--synthesis") == 0 && std::strcmp(argv[3], "--tasks") == 0) {
    for (const auto& j : io::read_linkages_csv(std::string(argv[2]) + "/linkages.csv")) linkages.push_back({j.C, j.D, j.F, j.G, j.H});
    spec = io::load_task_spec_file(argv[4]);
    if (argc >= 6) threads = std::atoi(argv[5]);
  } else {
    const int count = argc >= 2 ? std::atoi(argv[1]) : 300;
    if (argc >= 3) threads = std::atoi(argv[2]);
    spec = planted_spec(&linkages, count);
  }
  std::size_t n = 0;
  const double t = run(linkages, spec, threads, &n);
  std::printf("%zu linkages -> %zu candidates: %.3f s on %d threads, %.0f candidates/s, %.3f ms a candidate-thread\n",
              linkages.size(), n, t, threads, static_cast<double>(n) / t, 1e3 * t * threads / static_cast<double>(n));
  if (threads != 1) {
    const double t1 = run(linkages, spec, 1, &n);
    std::printf("one thread: %.3f s, %.0f candidates/s (speed-up %.2f)\n", t1, static_cast<double>(n) / t1, t1 / t);
  }
  return 0;
}
