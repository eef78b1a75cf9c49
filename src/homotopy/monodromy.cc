#include "homotopy/monodromy.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include "homotopy/parameter_homotopy.h"
#include "homotopy/remote_tracking.h"
#include "homotopy/set_file.h"
#include "homotopy/worker_threads.h"
#include "io/input_error.h"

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

// The graph: main nodes 0..K-1, every pair joined by m gamma arcs (K = 2, m = 3 by default: two loops,
// three paths per orbit), carried in both directions (the reverse of (p_u -> p_w, gamma) is
// (p_w -> p_u, 1 / gamma): the same arc, so a path carried back retraces itself). Each verification loop
// adds two nodes v1, v2 and the one-way triangle 0 -> v1 -> v2 -> 0 of fresh arcs.
constexpr int kProbe = -1;  // Task::edge of a probe: a fresh start pair tracked to the base

struct Edge {
  int u, w;
  Complex gamma;
  bool verification;
};

struct Task {
  int edge;
  int from;  // node the path starts at
  std::size_t solution;  // index at `from`, kMainGraph tasks only (for the done flags)
  std::vector<Complex> x;
  const std::atomic<std::uint8_t>* done = nullptr;  // main-edge tasks: the start's done flags and this slot's bit
  std::uint8_t bit = 0;
  bool retry = false;  // a main-edge path that failed once, tracked again with options.retry_tracker
  // The arc, filled in by push() on the coordinating thread: workers never index the node and edge
  // deques, which that thread appends to while they run.
  const Complex* p_from = nullptr;
  const Complex* p_to = nullptr;
  Complex gamma = 1.0;
};

struct Outcome {
  Task task;
  bool ok;
  std::vector<Complex> x;
};

struct Node {
  std::vector<Complex> p;
  SolutionStore store;
  // Per solution: bit s set when its main edge slot s is carried (by its own path along that edge or by
  // a path that arrived along it). Atomic, and in a deque for stable addresses: a worker about to track a
  // queued task first checks whether an arrival has carried its slot meanwhile (the arc is a bijection,
  // so the path would only find the solution that arrival came from).
  std::deque<std::atomic<std::uint8_t>> done;
  Node(std::vector<Complex> params, int n, double tol) : p(std::move(params)), store(n, tol) {}
};

std::vector<Complex> gaussian_parameters(std::mt19937_64& rng, std::size_t m) {
  std::normal_distribution<double> g;
  std::vector<Complex> p(m);
  for (auto& v : p) v = Complex(g(rng), g(rng)) / std::sqrt(2.0);
  return p;
}

// The gamma of an edge: its arc tau(t) = gamma t / (1 + (gamma - 1) t) bulges off the segment by an
// amount set by arg(gamma); |arg| < 2.5 keeps it away from passing through infinity.
Complex random_gamma(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  return std::polar(1.0, u(rng));
}

class Monodromy {
 public:
  Monodromy(const System& system, const GroupAction* group, const MonodromyOptions& options)
      : system_(system), group_(group), options_(options), n_(system.num_variables()),
        m_(static_cast<std::size_t>(system.num_parameters())), order_(group ? group->order() : 1),
        orbit_buffer_(static_cast<std::size_t>(order_ * n_)) {}

  MonodromyResult run(const std::vector<Complex>& base, const std::vector<std::vector<Complex>>& starts, bool resume);

 private:
  void build_graph(const std::vector<Complex>& base);
  std::vector<Complex> draw_parameters() {
    return options_.random_parameters ? options_.random_parameters(rng_) : gaussian_parameters(rng_, m_);
  }
  // The main edges, in a fixed order, and each main node's incident ones; slot = position in that list.
  void make_main_edges(const std::vector<Complex>& gammas);
  int slot_of(int node, int edge) const {
    const auto& list = incident_[static_cast<std::size_t>(node)];
    return static_cast<int>(std::find(list.begin(), list.end(), edge) - list.begin());
  }
  std::size_t lookup(int node, const Complex* x);
  void add_solution(int node, const Complex* x, int arrival_edge, bool from_verification);
  void process(Outcome&& outcome);
  void push(Task task);
  Outcome outcome_of(Task&& task, PathResult&& result) const;
  void rescue(PathResult& result, Tracker& refiner) const;
  static bool already_carried(const Task& task) {
    return task.done && (task.done->load(std::memory_order_relaxed) & task.bit);
  }
  void worker();
  void remote_worker(int slot);
  // A fresh one-way triangle through the base carrying up to max_sample random base solutions: the
  // saturation test once the graph is closed, and the estimate's probe while it grows.
  void start_verification_loop(std::size_t max_sample);
  // estimate_sample fresh start pairs tracked to the base (the estimate's recapture sample).
  void start_probes();
  void save_checkpoint() const;
  bool load_checkpoint(const std::vector<Complex>& base);
  bool load_checked_checkpoint(const std::vector<Complex>& base);
  MonodromyProgress progress(std::size_t pending) const;

  const System& system_;
  const GroupAction* group_;
  MonodromyOptions options_;
  int n_;
  std::size_t m_;
  int order_;
  std::vector<Complex> orbit_buffer_;
  std::mt19937_64 rng_;

  // Deques: queued tasks hold pointers into them while the coordinator appends probe and verification
  // nodes.
  std::deque<Node> nodes_;
  std::deque<Edge> edges_;
  int main_nodes_ = 0, per_pair_ = 1;
  std::vector<std::vector<int>> incident_;

  std::mutex mutex_;
  std::condition_variable work_ready_, result_ready_;
  std::deque<Task> tasks_;
  std::deque<Task> retry_tasks_;  // local threads only (their tracker options differ)
  std::deque<Outcome> outcomes_;
  std::size_t in_flight_ = 0;
  bool stop_ = false;
  std::atomic<std::size_t> skipped_ = 0;  // queued tasks whose slot an arrival carried first
  std::size_t retried_ = 0;               // main-edge paths tracked again after a failure

  std::size_t tracked_ = 0, failed_ = 0;
  double prior_seconds_ = 0;
  Clock::time_point start_time_;
  std::deque<std::uint8_t> recent_known_;  // main-graph arrivals at the base node, known or not
  std::size_t recent_known_count_ = 0;
  // Probe endpoints at the base: known or not, and how many orbits were known then.
  std::deque<std::pair<std::uint8_t, std::size_t>> probe_returns_;
  std::size_t probe_known_ = 0;
  double probe_known_total_ = 0;
  std::size_t probes_pending_ = 0;
  std::deque<std::vector<Complex>> probe_parameters_;
  int verification_done_ = 0, clean_loops_ = 0;
  std::size_t clean_samples_ = 0, loop_samples_ = 0;
  std::size_t verification_pending_ = 0;
  bool verification_found_new_ = false;
};

}  // namespace

std::string monodromy_graph_problem(int nodes, int per_pair) {
  if (nodes < 2 || nodes > 8) return "the monodromy graph needs 2 to 8 nodes, not " + std::to_string(nodes);
  if (per_pair < 1) return "the monodromy graph needs at least one edge per pair of nodes";
  if ((nodes - 1) * per_pair > 8)
    return "at most 8 edges may meet at a node: " + std::to_string(nodes) + " nodes with " + std::to_string(per_pair) +
           " edges per pair give " + std::to_string((nodes - 1) * per_pair);
  const int edges = nodes * (nodes - 1) / 2 * per_pair;
  if (edges - nodes + 1 < 2)
    return "the monodromy graph needs two independent loops: " + std::to_string(nodes) + " nodes with " +
           std::to_string(per_pair) + " edge(s) per pair have " + std::to_string(edges - nodes + 1);
  return {};
}

namespace {

void Monodromy::build_graph(const std::vector<Complex>& base) {
  rng_.seed(options_.seed);
  main_nodes_ = options_.nodes;
  per_pair_ = options_.edges_per_pair;
  nodes_.clear();
  nodes_.emplace_back(base, n_, options_.duplicate_tolerance);
  for (int k = 1; k < main_nodes_; ++k) nodes_.emplace_back(draw_parameters(), n_, options_.duplicate_tolerance);
  std::vector<Complex> gammas(static_cast<std::size_t>(main_nodes_ * (main_nodes_ - 1) / 2 * per_pair_));
  for (auto& g : gammas) g = random_gamma(rng_);
  make_main_edges(gammas);
}

void Monodromy::make_main_edges(const std::vector<Complex>& gammas) {
  edges_.clear();
  incident_.assign(static_cast<std::size_t>(main_nodes_), {});
  for (int u = 0; u < main_nodes_; ++u)
    for (int w = u + 1; w < main_nodes_; ++w)
      for (int r = 0; r < per_pair_; ++r) {
        int id = static_cast<int>(edges_.size());
        edges_.push_back({u, w, gammas.at(static_cast<std::size_t>(id)), false});
        incident_[static_cast<std::size_t>(u)].push_back(id);
        incident_[static_cast<std::size_t>(w)].push_back(id);
      }
}

std::size_t Monodromy::lookup(int node, const Complex* x) {
  SolutionStore& store = nodes_[static_cast<std::size_t>(node)].store;
  if (!group_) return store.find(x);
  int members = group_->orbit(x, orbit_buffer_.data()) ? order_ : 1;
  for (int k = 0; k < members; ++k) {
    std::size_t found = store.find(orbit_buffer_.data() + k * n_);
    if (found != SolutionStore::npos) return found;
  }
  return SolutionStore::npos;
}

// Probe and verification tasks go first: they measure the set as it is now, however long the main queue.
void Monodromy::push(Task task) {
  if (task.edge == kProbe) {  // the arc is filled in by start_probes
    std::lock_guard lock(mutex_);
    tasks_.push_front(std::move(task));
    work_ready_.notify_one();
    return;
  }
  const Edge& edge = edges_[static_cast<std::size_t>(task.edge)];
  const bool forward = edge.u == task.from;
  task.p_from = nodes_[static_cast<std::size_t>(task.from)].p.data();
  task.p_to = nodes_[static_cast<std::size_t>(forward ? edge.w : edge.u)].p.data();
  task.gamma = forward ? edge.gamma : 1.0 / edge.gamma;
  if (!edge.verification) {
    task.done = &nodes_[static_cast<std::size_t>(task.from)].done[task.solution];
    task.bit = static_cast<std::uint8_t>(1u << slot_of(task.from, task.edge));
  }
  std::lock_guard lock(mutex_);
  if (edge.verification)
    tasks_.push_front(std::move(task));
  else
    tasks_.push_back(std::move(task));
  work_ready_.notify_one();
}

void Monodromy::add_solution(int node, const Complex* x, int arrival_edge, bool from_verification) {
  Node& target = nodes_[static_cast<std::size_t>(node)];
  auto [index, inserted] = target.store.insert(x);
  if (!inserted) return;
  bool main = node < main_nodes_;
  if (main) target.done.emplace_back(0);
  std::vector<Complex> point(x, x + n_);
  if (main) {
    for (int edge : incident_[static_cast<std::size_t>(node)]) {
      if (edge == arrival_edge) {
        target.done[index].fetch_or(static_cast<std::uint8_t>(1u << slot_of(node, edge)));
        continue;
      }
      push({edge, node, index, point});
    }
    if (node == 0 && from_verification) verification_found_new_ = true;
  } else {
    // A verification node sends its solutions on around its one-way triangle.
    for (std::size_t edge = 0; edge < edges_.size(); ++edge) {
      const Edge& e = edges_[edge];
      if (e.verification && e.u == node) {
        ++verification_pending_;
        push({static_cast<int>(edge), node, index, point});
      }
    }
  }
}

void Monodromy::process(Outcome&& outcome) {
  const Task& task = outcome.task;
  if (task.edge == kProbe) {
    ++tracked_;
    --probes_pending_;
    if (!outcome.ok) {
      ++failed_;
      return;
    }
    const std::size_t count = nodes_[0].store.size();
    const bool known = lookup(0, outcome.x.data()) != SolutionStore::npos;
    probe_returns_.push_back({known, count});
    probe_known_ += known;
    probe_known_total_ += static_cast<double>(count);
    if (probe_returns_.size() > 2000) {
      probe_known_ -= probe_returns_.front().first;
      probe_known_total_ -= static_cast<double>(probe_returns_.front().second);
      probe_returns_.pop_front();
    }
    if (!known) add_solution(0, outcome.x.data(), -1, false);
    return;
  }
  const Edge& edge = edges_[static_cast<std::size_t>(task.edge)];
  int to = edge.u == task.from ? edge.w : edge.u;
  ++tracked_;
  if (edge.verification) --verification_pending_;
  if (!outcome.ok && !edge.verification && !task.retry) {
    // A failed edge is a hole in the graph: an orbit reachable only through it would be missed while the
    // set still closes. Once more with the careful tracker, on a local thread.
    Task again = std::move(outcome.task);
    again.retry = true;
    ++retried_;
    std::lock_guard lock(mutex_);
    retry_tasks_.push_back(std::move(again));
    work_ready_.notify_all();
    return;
  }
  if (!edge.verification) {
    Node& from = nodes_[static_cast<std::size_t>(task.from)];
    from.done[task.solution].fetch_or(static_cast<std::uint8_t>(1u << slot_of(task.from, task.edge)));
  }
  if (!outcome.ok) {
    ++failed_;
    return;
  }
  std::size_t known = lookup(to, outcome.x.data());
  if (to == 0 && !edge.verification) {
    recent_known_.push_back(known != SolutionStore::npos);
    recent_known_count_ += recent_known_.back();
    if (recent_known_.size() > 4000) {
      recent_known_count_ -= recent_known_.front();
      recent_known_.pop_front();
    }
  }
  if (known != SolutionStore::npos) {
    if (!edge.verification)
      nodes_[static_cast<std::size_t>(to)].done[known].fetch_or(static_cast<std::uint8_t>(1u << slot_of(to, task.edge)));
    return;
  }
  add_solution(to, outcome.x.data(), task.edge, edge.verification);
}

// An endpoint that is singular, or worse conditioned than max_condition, in the coordinates the path
// arrived in may be a nonsingular solution seen through a badly scaled member of its orbit (the group
// maps are nonlinear: measured on the Stephenson II set, a solution of condition 7e7 whose arriving
// member had 3e14). The best-conditioned member that Newton refines to a success stands for the orbit.
// `refiner` tracks the task's homotopy (t = 0 is the arrival node).
void Monodromy::rescue(PathResult& result, Tracker& refiner) const {
  if (!group_ || static_cast<int>(result.x.size()) != n_ || result.t != Complex(0.0)) return;
  if (is_success(result.code) && result.condition < options_.max_condition) return;
  if (result.code != PathCode::success && result.code != PathCode::singular) return;
  std::vector<Complex> members(static_cast<std::size_t>(order_ * n_));
  if (!group_->orbit(result.x.data(), members.data())) return;
  PathResult best;
  bool found = false;
  for (int k = 1; k < order_; ++k) {
    PathResult r = refiner.refine(members.data() + k * n_, 0.0);
    if (is_success(r.code) && r.condition < options_.max_condition && (!found || r.condition < best.condition)) {
      best = std::move(r);
      found = true;
    }
  }
  if (!found) return;
  best.steps = result.steps;
  best.rejected_steps = result.rejected_steps;
  result = std::move(best);
}

// A tracked path as the coordinator sees it: a success only for a finite, well-conditioned endpoint.
Outcome Monodromy::outcome_of(Task&& task, PathResult&& result) const {
  Outcome outcome{std::move(task), false, {}};
  if (is_success(result.code) && result.condition < options_.max_condition &&
      static_cast<int>(result.x.size()) == n_) {
    outcome.ok = std::all_of(result.x.begin(), result.x.end(),
                             [](const Complex& v) { return std::isfinite(v.real()) && std::isfinite(v.imag()); });
    outcome.x = std::move(result.x);
  }
  return outcome;
}

void Monodromy::worker() {
  ParameterHomotopy homotopy(system_, nodes_[0].p, nodes_[1].p, Complex(1.0));
  Tracker tracker(homotopy, options_.tracker);
  Tracker careful(homotopy, options_.retry_tracker);
  for (;;) {
    Task task;
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [&] { return stop_ || !tasks_.empty() || !retry_tasks_.empty(); });
      if (stop_) return;
      std::deque<Task>& queue = retry_tasks_.empty() ? tasks_ : retry_tasks_;
      task = std::move(queue.front());
      queue.pop_front();
      if (already_carried(task)) {
        ++skipped_;
        if (tasks_.empty() && in_flight_ == 0) result_ready_.notify_one();  // the coordinator may be idle
        continue;
      }
      ++in_flight_;
    }
    homotopy.set_parameters(task.p_from, task.p_to, task.gamma);
    PathResult result = (task.retry ? careful : tracker).track(task.x.data());
    rescue(result, careful);
    Outcome outcome = outcome_of(std::move(task), std::move(result));
    {
      std::lock_guard lock(mutex_);
      --in_flight_;
      outcomes_.push_back(std::move(outcome));
    }
    result_ready_.notify_one();
  }
}

// One remote slot: ships batches of queued tasks to the other process and reports their outcomes like a
// local worker. If the remote side fails, the batch goes back to the queue for the local threads and the
// slot closes.
void Monodromy::remote_worker(int slot) {
  std::vector<Task> batch;
  std::vector<PathJob> jobs;
  std::vector<PathResult> results;
  const std::size_t size = std::max<std::size_t>(1, options_.remote_batch);
  ParameterHomotopy homotopy(system_, nodes_[0].p, nodes_[1].p, Complex(1.0));  // for rescue() only
  Tracker refiner(homotopy, options_.retry_tracker);
  for (;;) {
    batch.clear();
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [&] { return stop_ || !tasks_.empty(); });
      if (stop_) return;
      while (!tasks_.empty() && batch.size() < size) {
        Task task = std::move(tasks_.front());
        tasks_.pop_front();
        if (already_carried(task)) {
          ++skipped_;
          continue;
        }
        batch.push_back(std::move(task));
      }
      if (batch.empty()) {
        result_ready_.notify_one();
        continue;
      }
      in_flight_ += batch.size();
    }
    jobs.clear();
    for (const Task& task : batch) jobs.push_back({task.p_from, task.p_to, task.gamma, task.x.data()});
    results.assign(batch.size(), PathResult{});
    bool ok = true;
    try {
      options_.remote->track(slot, jobs.data(), jobs.size(), options_.tracker, false, results.data());
    } catch (const std::exception&) {
      ok = false;
    }
    if (ok)
      for (std::size_t i = 0; i < batch.size(); ++i) {
        homotopy.set_parameters(batch[i].p_from, batch[i].p_to, batch[i].gamma);
        rescue(results[i], refiner);
      }
    {
      std::lock_guard lock(mutex_);
      in_flight_ -= batch.size();
      if (ok) {
        for (std::size_t i = 0; i < batch.size(); ++i)
          outcomes_.push_back(outcome_of(std::move(batch[i]), std::move(results[i])));
      } else {
        for (auto& task : batch) tasks_.push_front(std::move(task));
      }
    }
    if (!ok) {
      work_ready_.notify_all();
      return;
    }
    result_ready_.notify_one();
  }
}

void Monodromy::start_verification_loop(std::size_t max_sample) {
  int v1 = static_cast<int>(nodes_.size()), v2 = v1 + 1;
  nodes_.emplace_back(draw_parameters(), n_, options_.duplicate_tolerance);
  nodes_.emplace_back(draw_parameters(), n_, options_.duplicate_tolerance);
  int out_edge = static_cast<int>(edges_.size());
  edges_.push_back({0, v1, random_gamma(rng_), true});
  edges_.push_back({v1, v2, random_gamma(rng_), true});
  edges_.push_back({v2, 0, random_gamma(rng_), true});
  verification_found_new_ = false;
  // A random sample of the base solutions goes around the loop.
  std::size_t count = nodes_[0].store.size();
  std::size_t sample = std::min(count, max_sample);
  loop_samples_ = sample;
  std::vector<std::size_t> indices(count);
  for (std::size_t i = 0; i < count; ++i) indices[i] = i;
  std::shuffle(indices.begin(), indices.end(), rng_);
  for (std::size_t i = 0; i < sample; ++i) {
    const Complex* x = nodes_[0].store[indices[i]];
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
    Task task{kProbe, -1, 0, std::move(x)};
    task.p_from = probe_parameters_.back().data();
    task.p_to = nodes_[0].p.data();
    task.gamma = std::polar(1.0, angle(rng_));
    ++probes_pending_;
    push(std::move(task));
  }
  // Parameters of finished probes are dropped; the deque keeps the addresses of pending ones valid.
  while (probe_parameters_.size() > 4 * options_.estimate_sample) probe_parameters_.pop_front();
}

MonodromyProgress Monodromy::progress(std::size_t pending) const {
  MonodromyProgress pr;
  pr.orbits = nodes_[0].store.size();
  for (int k = 0; k < main_nodes_; ++k) pr.orbits_per_node.push_back(nodes_[static_cast<std::size_t>(k)].store.size());
  pr.paths_tracked = tracked_;
  pr.paths_failed = failed_;
  pr.paths_skipped = skipped_.load();
  pr.paths_retried = retried_;
  pr.pending = pending;
  pr.edges = main_nodes_ * (main_nodes_ - 1) / 2 * per_pair_;
  pr.seconds = prior_seconds_ + std::chrono::duration<double>(Clock::now() - start_time_).count();
  pr.paths_per_second = pr.seconds > 0 ? static_cast<double>(tracked_) / pr.seconds : 0;
  if (probe_returns_.size() >= 100 && probe_known_ > 0) {
    // Each return is known with probability K_i / N: N = sum K_i / (returns known).
    pr.estimated_orbits = probe_known_total_ / static_cast<double>(probe_known_);
    pr.estimate_returns = probe_returns_.size();
    const double known = std::min(1.0, static_cast<double>(pr.orbits) / pr.estimated_orbits);
    pr.estimate_error = pr.estimated_orbits * std::sqrt((1 - known) / (known * static_cast<double>(pr.estimate_returns)));
  } else if (recent_known_.size() >= 200 && recent_known_count_ > 0) {
    pr.estimated_orbits = static_cast<double>(pr.orbits) * static_cast<double>(recent_known_.size()) /
                          static_cast<double>(recent_known_count_);
  }
  pr.verification_loops_done = verification_done_;
  return pr;
}

void Monodromy::save_checkpoint() const {
  SetFile file;
  file.header = {{"kind", "monodromy-checkpoint"},
                 {"system", system_.name()},
                 {"variables", n_},
                 {"parameters", m_},
                 {"group_order", order_},
                 {"nodes", main_nodes_},
                 {"edges_per_pair", per_pair_},
                 {"seed", options_.seed},
                 {"paths_tracked", tracked_},
                 {"paths_failed", failed_},
                 {"seconds", progress(0).seconds}};
  std::vector<Complex> gammas;
  for (const Edge& e : edges_)
    if (!e.verification) gammas.push_back(e.gamma);
  file.complex_blocks["edges.gamma"] = gammas;
  for (int k = 0; k < main_nodes_; ++k) {
    const Node& node = nodes_[static_cast<std::size_t>(k)];
    std::string prefix = "node" + std::to_string(k) + ".";
    file.complex_blocks[prefix + "parameters"] = node.p;
    file.complex_blocks[prefix + "solutions"] = node.store.data();
    std::vector<std::uint8_t> done(node.done.size());
    for (std::size_t i = 0; i < done.size(); ++i) done[i] = node.done[i].load();
    file.byte_blocks[prefix + "done"] = std::move(done);
  }
  write_set_file(options_.checkpoint, file);
}

bool Monodromy::load_checkpoint(const std::vector<Complex>& base) {
  // A checkpoint whose checksum holds but whose header lacks a field or mistypes it (edited, or of another
  // version) is bad input, named, not an internal json exception.
  try {
    return load_checked_checkpoint(base);
  } catch (const nlohmann::json::exception& e) {
    throw io::InputError(options_.checkpoint.string() + ": malformed checkpoint header: " + e.what());
  } catch (const std::out_of_range& e) {
    throw io::InputError(options_.checkpoint.string() + ": malformed checkpoint: a block is missing");
  }
}

bool Monodromy::load_checked_checkpoint(const std::vector<Complex>& base) {
  SetFile file = read_set_file(options_.checkpoint);
  const std::string where = options_.checkpoint.string() + ": ";
  const auto& h = file.header;
  if (h.value("kind", "") != "monodromy-checkpoint" || h.value("system", "") != system_.name() ||
      h.value("variables", 0) != n_ || h.value("parameters", std::size_t{0}) != m_ ||
      h.value("group_order", 0) != order_)
    throw io::InputError(options_.checkpoint.string() + ": checkpoint of a different system or group");
  main_nodes_ = h.at("nodes").get<int>();
  per_pair_ = h.value("edges_per_pair", 1);  // checkpoints before edges_per_pair had complete graphs
  tracked_ = h.at("paths_tracked").get<std::size_t>();
  failed_ = h.at("paths_failed").get<std::size_t>();
  prior_seconds_ = h.at("seconds").get<double>();
  // The random stream continues past what the saved graph used.
  rng_.seed(options_.seed ^ (0x9e3779b97f4a7c15ull * (tracked_ + 1)));
  nodes_.clear();
  if (std::string problem = monodromy_graph_problem(main_nodes_, per_pair_); !problem.empty())
    throw io::InputError(options_.checkpoint.string() + ": " + problem);
  make_main_edges(file.complex_blocks.at("edges.gamma"));
  for (int k = 0; k < main_nodes_; ++k) {
    std::string prefix = "node" + std::to_string(k) + ".";
    const auto& parameters = file.complex_blocks.at(prefix + "parameters");
    const auto& sols = file.complex_blocks.at(prefix + "solutions");
    if (parameters.size() != m_)
      throw io::InputError(where + "block '" + prefix + "parameters': expected " + std::to_string(m_) + " values, found " +
                           std::to_string(parameters.size()));
    if (sols.size() % static_cast<std::size_t>(n_) != 0)
      throw io::InputError(where + "block '" + prefix + "solutions': not whole solutions of " + std::to_string(n_) +
                           " unknowns");
    nodes_.emplace_back(parameters, n_, options_.duplicate_tolerance);
    Node& node = nodes_.back();
    std::size_t count = sols.size() / static_cast<std::size_t>(n_);
    node.store.reserve(count);
    for (std::size_t i = 0; i < count; ++i) node.store.insert(sols.data() + i * static_cast<std::size_t>(n_));
    const auto& done = file.byte_blocks.at(prefix + "done");
    for (std::size_t i = 0; i < node.store.size(); ++i) node.done.emplace_back(i < done.size() ? done[i] : 0);
  }
  if (!base.empty() && (nodes_[0].p.size() != base.size() ||
      !std::equal(base.begin(), base.end(), nodes_[0].p.begin(),
                  [](const Complex& a, const Complex& b) { return std::abs(a - b) <= 1e-12 * (1 + std::abs(a)); })))
    throw io::InputError(options_.checkpoint.string() + ": checkpoint was made for other base parameters");
  // Re-queue every (solution, edge) not yet carried: work in flight at the kill is redone, never lost.
  for (int k = 0; k < main_nodes_; ++k) {
    Node& node = nodes_[static_cast<std::size_t>(k)];
    for (std::size_t i = 0; i < node.store.size(); ++i)
      for (int edge : incident_[static_cast<std::size_t>(k)]) {
        if (node.done[i] & (1u << slot_of(k, edge))) continue;
        push({edge, k, i, std::vector<Complex>(node.store[i], node.store[i] + n_)});
      }
  }
  return true;
}

MonodromyResult Monodromy::run(const std::vector<Complex>& base, const std::vector<std::vector<Complex>>& starts,
                               bool resume) {
  MonodromyResult result;
  result.group_order = order_;
  result.base_parameters = base;
  start_time_ = Clock::now();
  if (resume) {
    load_checkpoint(base);
  } else {
    if (std::string problem = monodromy_graph_problem(options_.nodes, options_.edges_per_pair); !problem.empty())
      throw std::invalid_argument(problem);
    build_graph(base);
    // Each start point is refined by Newton at the base parameters; only those that converge count.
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
    if (!any) {
      result.status = MonodromyStatus::no_start;
      return result;
    }
  }

  int threads = options_.threads > 0 ? options_.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Left by an exception (a failed thread start, an unwritable checkpoint), the pool stops and joins its workers.
  WorkerThreads pool(threads + (options_.remote ? options_.remote->slots() : 0), [this] {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    work_ready_.notify_all();
  });
  for (int t = 0; t < threads; ++t) pool.start([this] { worker(); });
  if (options_.remote)
    for (int slot = 0; slot < options_.remote->slots(); ++slot) pool.start([this, slot] { remote_worker(slot); });

  auto last_progress = Clock::now(), last_checkpoint = Clock::now(), last_probe = Clock::now();
  MonodromyStatus status = MonodromyStatus::saturated;
  for (;;) {
    std::deque<Outcome> batch;
    {
      std::unique_lock lock(mutex_);
      result_ready_.wait_for(lock, std::chrono::milliseconds(200), [&] { return !outcomes_.empty(); });
      batch.swap(outcomes_);
    }
    for (auto& outcome : batch) process(std::move(outcome));

    auto now = Clock::now();
    double elapsed = prior_seconds_ + std::chrono::duration<double>(now - start_time_).count();
    if (options_.progress && now - last_progress > std::chrono::seconds(1)) {
      std::size_t pending;
      {
        std::lock_guard lock(mutex_);
        pending = tasks_.size();
      }
      options_.progress(progress(pending));
      last_progress = now;
    }
    if (!options_.checkpoint.empty() && std::chrono::duration<double>(now - last_checkpoint).count() > options_.checkpoint_seconds) {
      save_checkpoint();
      last_checkpoint = now;
    }
    if (options_.target_orbits > 0 && nodes_[0].store.size() >= options_.target_orbits &&
        probe_returns_.size() >= options_.target_probe_returns) {
      status = MonodromyStatus::target_reached;
      break;
    }
    if (elapsed > options_.time_budget_seconds) {
      status = MonodromyStatus::budget_exhausted;
      break;
    }
    bool idle;
    {
      std::lock_guard lock(mutex_);
      idle = tasks_.empty() && retry_tasks_.empty() && in_flight_ == 0 && outcomes_.empty();
    }
    if (!idle) {
      if (options_.random_start_pair && options_.estimate_seconds > 0 && options_.estimate_sample > 0 &&
          probes_pending_ == 0 && std::chrono::duration<double>(now - last_probe).count() > options_.estimate_seconds) {
        start_probes();
        last_probe = now;
      }
      continue;
    }
    // The main graph is closed. Score the finished verification loop, then start another or stop.
    if (verification_done_ > 0) {
      if (verification_found_new_) {
        clean_loops_ = 0;
        clean_samples_ = 0;
      } else {
        ++clean_loops_;
        clean_samples_ += loop_samples_;
      }
    }
    if (clean_loops_ >= options_.verification_loops && clean_samples_ >= options_.verification_min_paths) break;
    ++verification_done_;
    start_verification_loop(options_.verification_sample);
  }
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  work_ready_.notify_all();
  pool.join();
  // Results that arrived after the stop still count (they are real tracked paths).
  for (auto& outcome : outcomes_) process(std::move(outcome));
  outcomes_.clear();
  if (!options_.checkpoint.empty()) save_checkpoint();

  result.status = status;
  result.base_parameters = nodes_[0].p;
  result.representatives = nodes_[0].store.data();
  result.orbits = nodes_[0].store.size();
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
