#include "candidates/candidate_analysis.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <numbers>
#include <stdexcept>
#include <thread>

namespace sixbar::candidates {

namespace {

int worker_count(int requested, std::size_t items) {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int threads = requested > 0 ? std::min(requested, cores) : cores;
  return static_cast<int>(std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(threads), items)));
}

int tasks_on_branch(const mechanism::FunctionAnalysis& a, int branch) {
  int n = 0;
  for (const auto& t : a.tasks) n += t.reached && t.branch == branch;
  return n;
}

}  // namespace

double CandidateMetrics::transmission_margin() const {
  return std::min(transmission.min, std::numbers::pi - transmission.max);
}

std::string BatchOptions::validate() const {
  if (threads < 0) return "threads must be 0 (all cores) or more";
  if (!(analysis.task_tolerance > 0)) return "the task tolerance must be positive";
  return {};
}

CandidateMetrics analyze_candidate(const mechanism::Linkage& linkage, const TaskSpec& spec,
                                   const mechanism::AnalysisOptions& options) {
  CandidateMetrics m;
  m.problem = mechanism::degeneracy(linkage);
  if (!m.problem.empty()) return m;
  const mechanism::TargetFunction target{[&spec](double phi) { return spec.target.value(phi); }, spec.phi_start};
  const mechanism::FunctionAnalysis a = mechanism::analyze_function_generator(linkage, &spec.tasks, &target, options);
  m.analysed = true;
  m.crank_fully_rotates = a.crank_fully_rotates;
  m.k = a.task_points_reached;
  m.k_on_working_branch = a.task_points_branch >= 0 && a.task_points_branch == a.working_branch;
  m.working_branch_tasks = a.working_branch >= 0 ? tasks_on_branch(a, a.working_branch) : 0;
  m.defects = a.defects;
  m.structural_error = a.structural_error.value_or(std::numbers::pi);
  m.structural_error_phi = a.structural_error_phi;
  m.structural_error_at_tasks = a.structural_error_at_tasks;
  m.transmission = a.transmission;
  m.link_length_ratio = a.link_length_ratio;
  m.footprint = a.footprint;
  m.branches = static_cast<int>(a.turn.branches.size());
  m.circuits = a.turn.num_circuits;
  m.turning_points = static_cast<int>(a.turn.turning_points.size());
  return m;
}

std::vector<CandidateMetrics> analyze_candidates(const CandidateSet& set, const TaskSpec& spec,
                                                 const BatchOptions& options) {
  if (const std::string why = options.validate(); !why.empty()) throw std::invalid_argument(why);
  const std::size_t n = set.candidates.size();
  std::vector<CandidateMetrics> metrics(n);
  std::atomic<std::size_t> next{0}, done{0};
  auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      metrics[i] = analyze_candidate(set.candidates[i].linkage, spec, options.analysis);
      ++done;
    }
  };
  {
    std::vector<std::jthread> workers;
    const int threads = worker_count(options.threads, n);
    for (int t = 1; t < threads; ++t) workers.emplace_back(work);
    if (options.progress) {
      // The calling thread reports while the workers run, then joins the work.
      std::jthread reporter([&](std::stop_token stop) {
        while (!stop.stop_requested() && done < n) {
          options.progress(done.load(), n);
          std::this_thread::sleep_for(std::chrono::milliseconds(250));
        }
      });
      work();
      reporter.request_stop();
    } else {
      work();
    }
  }
  if (options.progress) options.progress(n, n);
  return metrics;
}

}  // namespace sixbar::candidates
