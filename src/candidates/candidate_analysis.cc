#include "candidates/candidate_analysis.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <numbers>
#include <functional>
#include <mutex>
#include <stdexcept>

#include "candidates/cognate_motion.h"
#include "candidates/motion_extent.h"
#include "candidates/rotation_series.h"
#include "concurrency/parallel_for.h"
#include "concurrency/thread_count.h"
#include "mechanism/linkage.h"

namespace sixbar::candidates {

namespace {

// BatchOptions::progress at most every 250 ms, from whichever worker finds it due (one at a time).
class ProgressTicker {
 public:
  explicit ProgressTicker(const std::function<void(std::size_t, std::size_t)>& report, std::size_t total)
      : report_(report), total_(total), last_(std::chrono::steady_clock::now()) {}
  void add(std::size_t items) {
    const std::size_t done = done_ += items;
    if (!report_) return;
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    report_(done, total_);
  }

 private:
  const std::function<void(std::size_t, std::size_t)>& report_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_;
};

int tasks_on_branch(const mechanism::FunctionAnalysis& a, int branch) {
  int n = 0;
  for (const auto& t : a.tasks) n += t.reached && t.branch == branch;
  return n;
}

mechanism::FunctionAnalysis full_analysis(const mechanism::Linkage& linkage, const TaskSpec& spec,
                                          const mechanism::AnalysisOptions& options) {
  const mechanism::TargetFunction target{[&spec](double phi) { return rotation_series_value(spec.target, phi); },
                                        spec.phi_start};
  return mechanism::analyze_function_generator(linkage, &spec.tasks, &target, options);
}

CandidateMetrics reduce(const mechanism::FunctionAnalysis& a) {
  CandidateMetrics m;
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

// A cognate's metrics from the traced base: everything but the link lengths and what depends on where its
// joints go is the base's (the same psi(phi) on every branch); those are taken along the base's working
// branch through the cognate map (cognate_motion.h).
CandidateMetrics cognate_metrics(const CandidateMetrics& base_metrics, const mechanism::FunctionAnalysis& a,
                                 const mechanism::Linkage& base, const mechanism::Linkage& member, int element) {
  CandidateMetrics m = base_metrics;
  m.link_length_ratio = mechanism::link_lengths(member).ratio();
  if (a.working_branch < 0) return m;
  const mechanism::Branch& w = a.turn.branches[static_cast<std::size_t>(a.working_branch)];
  const CognateMap map(base, element);
  MotionExtent extent;
  for (std::size_t k = 0; k < w.phi.size(); ++k) {
    const mechanism::Configuration& c = w.configurations[k];
    extent.add(map(mechanism::moved(base, std::polar(1.0, w.phi[k]), c.R, c.S)));
  }
  m.transmission = extent.transmission();
  m.footprint = extent.footprint();
  return m;
}

// Candidates [first, last) of one triple: the first sound member traced, the others derived from it where
// they are its images.
void analyze_triple(const CandidateSet& set, std::size_t first, std::size_t last, const TaskSpec& spec,
                    const mechanism::AnalysisOptions& options, double tolerance, CandidateMetrics* metrics) {
  std::size_t base = last;
  for (std::size_t i = first; i < last; ++i) {
    metrics[i].problem = mechanism::degeneracy(set.candidates[i].linkage);
    if (metrics[i].problem.empty() && base == last) base = i;
  }
  if (base == last) return;
  const mechanism::Linkage& L = set.candidates[base].linkage;
  const mechanism::FunctionAnalysis a = full_analysis(L, spec, options);
  metrics[base] = reduce(a);
  for (std::size_t i = first; i < last; ++i) {
    if (i == base || !metrics[i].problem.empty()) continue;
    const mechanism::Linkage& member = set.candidates[i].linkage;
    const int element = orbit_element(L, member, tolerance);
    metrics[i] = element >= 0 ? cognate_metrics(metrics[base], a, L, member, element)
                              : reduce(full_analysis(member, spec, options));
  }
}

// The units of work: runs of up to 3 consecutive candidates of one triple, or single candidates.
std::vector<std::size_t> unit_starts(const CandidateSet& set, bool by_triple) {
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < set.candidates.size(); ++i)
    if (!by_triple || i == 0 || set.candidates[i].triple != set.candidates[i - 1].triple || i - starts.back() == 3)
      starts.push_back(i);
  starts.push_back(set.candidates.size());
  return starts;
}

}  // namespace

double CandidateMetrics::transmission_margin() const { return transmission.margin(); }

std::string BatchOptions::validate() const {
  if (threads < 0) return "threads must be 0 (all cores) or more";
  if (!(analysis.task_tolerance > 0)) return "the task tolerance must be positive";
  if (!(cognate_tolerance >= 0 && cognate_tolerance < 1e-2)) return "the cognate tolerance must lie in [0, 1e-2)";
  return {};
}

CandidateMetrics analyze_candidate(const mechanism::Linkage& linkage, const TaskSpec& spec,
                                   const mechanism::AnalysisOptions& options) {
  CandidateMetrics m;
  m.problem = mechanism::degeneracy(linkage);
  if (!m.problem.empty()) return m;
  return reduce(full_analysis(linkage, spec, options));
}

std::vector<CandidateMetrics> analyze_candidates(const CandidateSet& set, const TaskSpec& spec,
                                                 const BatchOptions& options) {
  if (const std::string why = options.validate(); !why.empty()) throw std::invalid_argument(why);
  const std::size_t n = set.candidates.size();
  std::vector<CandidateMetrics> metrics(n);
  const std::vector<std::size_t> starts = unit_starts(set, options.share_cognates);
  const std::size_t units = starts.size() - 1;
  ProgressTicker ticker(options.progress, n);
  if (options.progress) options.progress(0, n);
  // One unit (a triple, or one candidate) a claim: the units' costs differ by orders of magnitude.
  concurrency::parallel_for(units, concurrency::resolve_threads(options.threads), 1, [&](std::size_t first, std::size_t last) {
    for (std::size_t u = first; u < last; ++u) {
      analyze_triple(set, starts[u], starts[u + 1], spec, options.analysis, options.cognate_tolerance, metrics.data());
      ticker.add(starts[u + 1] - starts[u]);
    }
  });
  if (options.progress) options.progress(n, n);
  return metrics;
}

}  // namespace sixbar::candidates
