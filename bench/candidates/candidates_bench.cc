// Throughput of the candidates stage (docs/candidates.md): design candidates analysed per second.
//   candidates_bench [COUNT [THREADS]]                 random linkages against a planted task and target
//   candidates_bench --synthesis DIR --tasks TASKS.json [THREADS]   a real synthesis (linkages.csv)
// Prints, with the cognates of a triple sharing one trace (the default) and with every candidate traced
// alone: the wall and CPU seconds on the given threads and on one, the CPU time a candidate, and the wall
// time 30,000 candidates would take at that rate (the goal: 10 s on 2 cores).
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "candidates/cognate_motion.h"
#include "candidates/evaluation.h"
#include "io/linkages_csv.h"
#include "io/task_spec_file.h"
#include "support/planting.h"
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

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void run(const std::vector<mechanism::Linkage>& linkages, const candidates::TaskSpec& spec, int threads, bool share) {
  candidates::EvaluationOptions o;
  o.batch.threads = threads;
  o.batch.share_cognates = share;
  const double cpu0 = cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  const candidates::Evaluation e = candidates::evaluate_candidates(linkages, spec, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = cpu_seconds() - cpu0;
  const double n = static_cast<double>(e.set.candidates.size());
  if (share) {  // how many members were derived from a traced one (the rest were traced themselves)
    std::size_t derived = 0;
    for (std::size_t t = 0; t < e.set.triples(); ++t) {
      std::size_t base = 3 * t;
      while (base < 3 * t + 3 && !mechanism::degeneracy(e.set.candidates[base].linkage).empty()) ++base;
      for (std::size_t i = base + 1; i < 3 * t + 3; ++i)
        derived += mechanism::degeneracy(e.set.candidates[i].linkage).empty() &&
                   candidates::orbit_element(e.set.candidates[base].linkage, e.set.candidates[i].linkage,
                                             o.batch.cognate_tolerance) >= 0;
    }
    std::printf("%zu triples: %zu members derived from the traced one, %zu traced\n", e.set.triples(), derived,
                e.set.candidates.size() - derived);
  }
  std::printf("%-11s %zu linkages -> %zu candidates, %d thread%s: wall %.3f s (%.0f candidates/s), CPU %.3f s, "
              "%.3f ms CPU a candidate; 30,000 candidates: %.1f s at this wall rate, %.1f s on %d free core%s\n",
              share ? "shared" : "independent", linkages.size(), e.set.candidates.size(), threads, threads == 1 ? "" : "s",
              wall, n / wall, cpu, 1e3 * cpu / n, 3e4 * wall / n, 3e4 * cpu / n / threads, threads, threads == 1 ? "" : "s");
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
  for (bool share : {true, false}) {
    run(linkages, spec, threads, share);
    if (threads != 1) run(linkages, spec, 1, share);
  }
  return 0;
}
