#include "homotopy/monodromy.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "concurrency/run_workers.h"
#include "concurrency/thread_count.h"
#include "homotopy/capture_recapture.h"
#include "homotopy/monodromy_checkpoint.h"
#include "homotopy/monodromy_graph.h"
#include "homotopy/monodromy_queue.h"
#include "homotopy/monodromy_workers.h"
#include "homotopy/parameter_homotopy.h"
#include "homotopy/remote_tracking.h"

namespace sixbar::homotopy {

const char* to_string(MonodromyStatus status) {
  switch (status) {
    case MonodromyStatus::saturated: return "saturated";
    case MonodromyStatus::target_reached: return "target_reached";
    case MonodromyStatus::budget_exhausted: return "budget_exhausted";
    case MonodromyStatus::no_start: return "no_start";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;

// The saturation test once the main graph is closed: consecutive fresh verification loops that found
// nothing new, and the samples they carried (MonodromyOptions::verification_loops, _min_paths).
struct SaturationTest {
  int loops_started = 0, clean_loops = 0;
  std::size_t clean_samples = 0, loop_samples = 0;
  bool found_new = false;  // by the loop now running
  // Scores the finished loop (if any); true when the set counts as saturated.
  bool score(const MonodromyOptions& options) {
    if (loops_started > 0) {
      if (found_new) {
        clean_loops = 0;
        clean_samples = 0;
      } else {
        ++clean_loops;
        clean_samples += loop_samples;
      }
    }
    return clean_loops >= options.verification_loops && clean_samples >= options.verification_min_paths;
  }
};

// The coordinating thread of a run: it alone reads and grows the graph, feeding the workers' queue and
// processing their outcomes.
class Monodromy {
 public:
  Monodromy(const System& system, const GroupAction* group, const MonodromyOptions& options)
      : system_(system), group_(group), options_(options), n_(system.num_variables()),
        m_(static_cast<std::size_t>(system.num_parameters())), order_(group ? group->order() : 1),
        orbit_buffer_(static_cast<std::size_t>(order_ * n_)), graph_(n_, options.duplicate_tolerance) {}

  MonodromyResult run(const std::vector<Complex>& base, const std::vector<std::vector<Complex>>& starts, bool resume);

 private:
  bool start_fresh(const std::vector<Complex>& base, const std::vector<std::vector<Complex>>& starts);
  void resume_from_checkpoint(const std::vector<Complex>& base);
  MonodromyStatus coordinate();
  // One pass of the coordinator: true (with `status`) when the run should end.
  bool step(MonodromyStatus& status, Clock::time_point& last_progress, Clock::time_point& last_checkpoint,
            Clock::time_point& last_probe);
  std::vector<Complex> draw_parameters() {
    return options_.random_parameters ? options_.random_parameters(rng_) : gaussian_parameters(rng_, m_);
  }
  std::size_t lookup(int node, const Complex* x);
  void add_solution(int node, const Complex* x, int arrival_edge, bool from_verification);
  void process(MonodromyOutcome&& outcome);
  void process_probe(MonodromyOutcome&& outcome);
  void push(MonodromyTask task);
  // A fresh one-way triangle through the base carrying up to max_sample random base solutions.
  void start_verification_loop(std::size_t max_sample);
  // estimate_sample fresh start pairs tracked to the base (the estimate's recapture sample).
  void start_probes();
  void save_checkpoint() const;
  MonodromyProgress progress(std::size_t pending) const;

  const System& system_;
  const GroupAction* group_;
  MonodromyOptions options_;
  int n_;
  std::size_t m_;
  int order_;
  std::vector<Complex> orbit_buffer_;
  std::mt19937_64 rng_;
  MonodromyGraph graph_;
  MonodromyQueue queue_;
  CaptureRecapture estimate_;
  SaturationTest saturation_;

  std::size_t tracked_ = 0, failed_ = 0, retried_ = 0;
  double prior_seconds_ = 0;
  Clock::time_point start_time_;
  std::size_t probes_pending_ = 0;
  // Probe start parameters; a deque keeps the addresses of pending probes' parameters valid.
  std::deque<std::vector<Complex>> probe_parameters_;
  std::size_t verification_pending_ = 0;
};

std::size_t Monodromy::lookup(int node, const Complex* x) {
  SolutionStore& store = graph_.node(node).store;
  if (!group_) return store.find(x);
  int members = group_->orbit(x, orbit_buffer_.data()) ? order_ : 1;
  for (int k = 0; k < members; ++k) {
    std::size_t found = store.find(orbit_buffer_.data() + k * n_);
    if (found != SolutionStore::npos) return found;
  }
  return SolutionStore::npos;
}

// Probe and verification tasks go first: they measure the set as it is now, however long the main queue.
void Monodromy::push(MonodromyTask task) {
  if (task.edge == kProbeEdge) return queue_.push(std::move(task), MonodromyQueue::Place::front);  // arc set by start_probes
  const MonodromyEdge& edge = graph_.edge(task.edge);
  const bool forward = edge.u == task.from;
  task.p_from = graph_.node(task.from).p.data();
  task.p_to = graph_.node(forward ? edge.w : edge.u).p.data();
  task.gamma = forward ? edge.gamma : 1.0 / edge.gamma;
  if (!edge.verification) {
    task.done = &graph_.node(task.from).done[task.solution];
    task.bit = graph_.slot_bit(task.from, task.edge);
  }
  queue_.push(std::move(task), edge.verification ? MonodromyQueue::Place::front : MonodromyQueue::Place::back);
}

void Monodromy::add_solution(int node, const Complex* x, int arrival_edge, bool from_verification) {
  MonodromyNode& target = graph_.node(node);
  auto [index, inserted] = target.store.insert(x);
  if (!inserted) return;
  std::vector<Complex> point(x, x + n_);
  if (graph_.is_main(node)) {
    target.done.emplace_back(0);
    for (int edge : graph_.incident(node)) {
      if (edge == arrival_edge) {
        target.done[index].fetch_or(graph_.slot_bit(node, edge));
        continue;
      }
      push({edge, node, index, point});
    }
    if (node == 0 && from_verification) saturation_.found_new = true;
    return;
  }
  // A verification node sends its solutions on around its one-way triangle.
  for (std::size_t edge = 0; edge < graph_.num_edges(); ++edge) {
    const MonodromyEdge& e = graph_.edge(static_cast<int>(edge));
    if (e.verification && e.u == node) {
      ++verification_pending_;
      push({static_cast<int>(edge), node, index, point});
    }
  }
}

void Monodromy::process_probe(MonodromyOutcome&& outcome) {
  ++tracked_;
  --probes_pending_;
  if (!outcome.ok) {
    ++failed_;
    return;
  }
  const bool known = lookup(0, outcome.x.data()) != SolutionStore::npos;
  estimate_.add_probe_return(known, graph_.node(0).store.size());
  if (!known) add_solution(0, outcome.x.data(), -1, false);
}

void Monodromy::process(MonodromyOutcome&& outcome) {
  const MonodromyTask& task = outcome.task;
  if (task.edge == kProbeEdge) return process_probe(std::move(outcome));
  const MonodromyEdge& edge = graph_.edge(task.edge);
  const int to = edge.u == task.from ? edge.w : edge.u;
  ++tracked_;
  if (edge.verification) --verification_pending_;
  if (!outcome.ok && !edge.verification && !task.retry) {
    // A failed edge is a hole in the graph: an orbit reachable only through it would be missed while the
    // set still closes. Once more with the careful tracker, on a local thread.
    MonodromyTask again = std::move(outcome.task);
    again.retry = true;
    ++retried_;
    queue_.push(std::move(again), MonodromyQueue::Place::retry);
    return;
  }
  if (!edge.verification) graph_.node(task.from).done[task.solution].fetch_or(graph_.slot_bit(task.from, task.edge));
  if (!outcome.ok) {
    ++failed_;
    return;
  }
  const std::size_t known = lookup(to, outcome.x.data());
  if (to == 0 && !edge.verification) estimate_.add_base_arrival(known != SolutionStore::npos);
  if (known != SolutionStore::npos) {
    if (!edge.verification) graph_.node(to).done[known].fetch_or(graph_.slot_bit(to, task.edge));
    return;
  }
  add_solution(to, outcome.x.data(), task.edge, edge.verification);
}

void Monodromy::start_verification_loop(std::size_t max_sample) {
  std::vector<Complex> p1 = draw_parameters();
  std::vector<Complex> p2 = draw_parameters();
  Complex gammas[3];
  for (Complex& g : gammas) g = random_gamma(rng_);
  const int out_edge = graph_.add_verification_triangle(std::move(p1), std::move(p2), gammas);
  saturation_.found_new = false;
  // A random sample of the base solutions goes around the loop.
  const SolutionStore& base = graph_.node(0).store;
  const std::size_t count = base.size();
  const std::size_t sample = std::min(count, max_sample);
  saturation_.loop_samples = sample;
  std::vector<std::size_t> indices(count);
  for (std::size_t i = 0; i < count; ++i) indices[i] = i;
  std::shuffle(indices.begin(), indices.end(), rng_);
  for (std::size_t i = 0; i < sample; ++i) {
    const Complex* x = base[indices[i]];
    ++verification_pending_;
    push({out_edge, 0, indices[i], std::vector<Complex>(x, x + n_)});
  }
}

void Monodromy::start_probes() {
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  for (std::size_t i = 0; i < options_.estimate_sample; ++i) {
    std::vector<Complex> x(static_cast<std::size_t>(n_)), p(m_);
    options_.random_start_pair(rng_, x, p);
    if (x.size() != static_cast<std::size_t>(n_) || p.size() != m_) continue;
    probe_parameters_.push_back(std::move(p));
    MonodromyTask task{kProbeEdge, -1, 0, std::move(x)};
    task.p_from = probe_parameters_.back().data();
    task.p_to = graph_.node(0).p.data();
    task.gamma = std::polar(1.0, angle(rng_));
    ++probes_pending_;
    push(std::move(task));
  }
  // Parameters of finished probes are dropped; the deque keeps the addresses of pending ones valid.
  while (probe_parameters_.size() > 4 * options_.estimate_sample) probe_parameters_.pop_front();
}

MonodromyProgress Monodromy::progress(std::size_t pending) const {
  MonodromyProgress pr;
  pr.orbits = graph_.node(0).store.size();
  for (int k = 0; k < graph_.main_nodes(); ++k) pr.orbits_per_node.push_back(graph_.node(k).store.size());
  pr.paths_tracked = tracked_;
  pr.paths_failed = failed_;
  pr.paths_skipped = queue_.skipped();
  pr.paths_retried = retried_;
  pr.pending = pending;
  pr.edges = graph_.main_edges();
  pr.seconds = prior_seconds_ + std::chrono::duration<double>(Clock::now() - start_time_).count();
  pr.paths_per_second = pr.seconds > 0 ? static_cast<double>(tracked_) / pr.seconds : 0;
  const OrbitEstimate e = estimate_.estimate(pr.orbits);
  pr.estimated_orbits = e.orbits;
  pr.estimate_returns = e.returns;
  pr.estimate_error = e.error;
  pr.verification_loops_done = saturation_.loops_started;
  return pr;
}

void Monodromy::save_checkpoint() const {
  save_monodromy_checkpoint(options_.checkpoint, system_, order_, options_.seed, graph_,
                            {tracked_, failed_, progress(0).seconds});
}

// The main graph from the start points, each refined by Newton at the base parameters (only those that
// converge count); false when none does.
bool Monodromy::start_fresh(const std::vector<Complex>& base, const std::vector<std::vector<Complex>>& starts) {
  if (std::string problem = monodromy_graph_problem(options_.nodes, options_.edges_per_pair); !problem.empty())
    throw std::invalid_argument(problem);
  rng_.seed(options_.seed);
  std::vector<std::vector<Complex>> parameters{base};
  for (int k = 1; k < options_.nodes; ++k) parameters.push_back(draw_parameters());
  std::vector<Complex> gammas(static_cast<std::size_t>(options_.nodes * (options_.nodes - 1) / 2 * options_.edges_per_pair));
  for (auto& g : gammas) g = random_gamma(rng_);
  graph_.reset(options_.nodes, options_.edges_per_pair, gammas);
  for (auto& p : parameters) graph_.add_node(std::move(p));
  ParameterHomotopy at_base(system_, base, base, Complex(1.0));
  Tracker refiner(at_base, options_.tracker);
  bool any = false;
  for (const auto& x : starts) {
    if (static_cast<int>(x.size()) != n_) continue;
    PathResult refined = refiner.refine(x.data(), 0.0);
    if (!is_success(refined.code)) continue;
    add_solution(0, refined.x.data(), -1, false);
    any = true;
  }
  return any;
}

void Monodromy::resume_from_checkpoint(const std::vector<Complex>& base) {
  const MonodromyCheckpointCounts counts = load_monodromy_checkpoint(options_.checkpoint, system_, order_, base, graph_);
  tracked_ = counts.paths_tracked;
  failed_ = counts.paths_failed;
  prior_seconds_ = counts.seconds;
  // The random stream continues past what the saved graph used.
  rng_.seed(options_.seed ^ (0x9e3779b97f4a7c15ull * (tracked_ + 1)));
  // Re-queue every (solution, edge) not yet carried: work in flight at the kill is redone, never lost.
  for (int k = 0; k < graph_.main_nodes(); ++k) {
    MonodromyNode& node = graph_.node(k);
    for (std::size_t i = 0; i < node.store.size(); ++i)
      for (int edge : graph_.incident(k)) {
        if (node.done[i] & graph_.slot_bit(k, edge)) continue;
        push({edge, k, i, std::vector<Complex>(node.store[i], node.store[i] + n_)});
      }
  }
}

bool Monodromy::step(MonodromyStatus& status, Clock::time_point& last_progress, Clock::time_point& last_checkpoint,
                     Clock::time_point& last_probe) {
  for (auto& outcome : queue_.outcomes(std::chrono::milliseconds(200))) process(std::move(outcome));
  const auto now = Clock::now();
  const double elapsed = prior_seconds_ + std::chrono::duration<double>(now - start_time_).count();
  if (options_.progress && now - last_progress > std::chrono::seconds(1)) {
    options_.progress(progress(queue_.pending()));
    last_progress = now;
  }
  if (!options_.checkpoint.empty() &&
      std::chrono::duration<double>(now - last_checkpoint).count() > options_.checkpoint_seconds) {
    save_checkpoint();
    last_checkpoint = now;
  }
  if (options_.target_orbits > 0 && graph_.node(0).store.size() >= options_.target_orbits &&
      estimate_.probe_returns() >= options_.target_probe_returns) {
    status = MonodromyStatus::target_reached;
    return true;
  }
  if (elapsed > options_.time_budget_seconds) {
    status = MonodromyStatus::budget_exhausted;
    return true;
  }
  if (!queue_.idle()) {
    if (options_.random_start_pair && options_.estimate_seconds > 0 && options_.estimate_sample > 0 &&
        probes_pending_ == 0 && std::chrono::duration<double>(now - last_probe).count() > options_.estimate_seconds) {
      start_probes();
      last_probe = now;
    }
    return false;
  }
  // The main graph is closed. Score the finished verification loop, then start another or stop.
  status = MonodromyStatus::saturated;
  if (saturation_.score(options_)) return true;
  ++saturation_.loops_started;
  start_verification_loop(options_.verification_sample);
  return false;
}

// The coordinator's loop, until saturation, the target or the budget; then the workers are stopped.
MonodromyStatus Monodromy::coordinate() {
  auto last_progress = Clock::now(), last_checkpoint = Clock::now(), last_probe = Clock::now();
  MonodromyStatus status = MonodromyStatus::saturated;
  while (!queue_.stopped() && !step(status, last_progress, last_checkpoint, last_probe)) {}
  queue_.stop();
  return status;
}

MonodromyResult Monodromy::run(const std::vector<Complex>& base, const std::vector<std::vector<Complex>>& starts,
                               bool resume) {
  MonodromyResult result;
  result.group_order = order_;
  result.base_parameters = base;
  start_time_ = Clock::now();
  if (resume) {
    resume_from_checkpoint(base);
  } else if (!start_fresh(base, starts)) {
    result.status = MonodromyStatus::no_start;
    return result;
  }
  // Worker 0, the calling thread, coordinates; then the local path workers, then one per remote slot. Left
  // by an exception (a failed thread start, an unwritable checkpoint), the queue stops and all are joined.
  const int threads = concurrency::resolve_threads(options_.threads);
  const int slots = options_.remote ? options_.remote->slots() : 0;
  MonodromyWorkers workers(system_, group_, options_, graph_.node(0).p, graph_.node(1).p, queue_);
  MonodromyStatus status = MonodromyStatus::saturated;
  concurrency::run_workers(
      1 + threads + slots,
      [&](int w) {
        if (w == 0) status = coordinate();
        else if (w <= threads) workers.local();
        else workers.remote(w - 1 - threads);
      },
      [&] { queue_.stop(); });
  // Results that arrived after the stop still count (they are real tracked paths).
  for (auto& outcome : queue_.outcomes(std::chrono::milliseconds(0))) process(std::move(outcome));
  if (!options_.checkpoint.empty()) save_checkpoint();

  result.status = status;
  result.base_parameters = graph_.node(0).p;
  result.representatives = graph_.node(0).store.data();
  result.orbits = graph_.node(0).store.size();
  result.statistics = progress(0);
  if (options_.progress) options_.progress(result.statistics);
  return result;
}

}  // namespace

MonodromyResult solve_monodromy(const System& system, const std::vector<Complex>& base_parameters,
                                const std::vector<std::vector<Complex>>& start_solutions, const GroupAction* group,
                                const MonodromyOptions& options, bool resume) {
  Monodromy monodromy(system, group, options);
  return monodromy.run(base_parameters, start_solutions, resume);
}

}  // namespace sixbar::homotopy
