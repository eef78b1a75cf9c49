#include "homotopy/solve.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "concurrency/ordered_pipeline.h"
#include "concurrency/run_workers.h"
#include "concurrency/thread_count.h"
#include "homotopy/lane_group.h"
#include "homotopy/lockstep_tracker.h"
#include "homotopy/parameter_homotopy.h"
#include "homotopy/polynomial_system.h"
#include "homotopy/projective_total_degree.h"
#include "homotopy/scaling.h"
#include "homotopy/scalar.h"
#include "homotopy/total_degree.h"

namespace sixbar::homotopy {
namespace {

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double weighted_distance(const std::vector<Complex>& a, const Complex* b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, abs2(a[i] - b[i]) / std::max(1.0, abs2(a[i])));
  return std::sqrt(m);
}

// Distinct finite solutions, found through a hash of a random real projection quantized to cells wider
// than the tolerance (neighbouring cells are searched). The cell width scales with the binary exponent of
// max(1, |x|_inf), so points within the weighted tolerance of each other always meet: same or adjacent
// exponent, same or adjacent cell.
class DistinctSet {
 public:
  DistinctSet(int n, double tolerance, std::uint64_t seed) : n_(n), tolerance_(tolerance), weights_(n) {
    for (int i = 0; i < n; ++i) {
      auto u = [&](int k) { return static_cast<double>(path_seed(seed, 2 * i + k) >> 11) * 0x1.0p-53; };
      weights_[i] = Complex(u(0) - 0.5, u(1) - 0.5);  // |w_i| < 1
    }
  }
  // True when x was not in the set (and inserts it).
  bool insert(const std::vector<Complex>& x) {
    double scale = 1;
    for (const Complex& v : x) scale = std::max(scale, std::abs(v));
    double proj = 0;
    for (int i = 0; i < n_; ++i) proj += (weights_[i] * x[i]).real();
    const int exponent = std::ilogb(scale);
    for (int e = exponent - 1; e <= exponent + 1; ++e) {
      const long long k = cell_of(proj, e);
      for (long long c = k - 1; c <= k + 1; ++c) {
        auto it = cells_.find(Key{e, c});
        if (it == cells_.end()) continue;
        for (std::size_t index : it->second)
          if (weighted_distance(x, &points_[index * n_]) < tolerance_) return false;
      }
    }
    cells_[Key{exponent, cell_of(proj, exponent)}].push_back(points_.size() / n_);
    points_.insert(points_.end(), x.begin(), x.end());
    return true;
  }

 private:
  struct Key {
    int exponent;
    long long cell;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return std::hash<long long>()(k.cell * 0x9e3779b97f4a7c15LL + k.exponent);
    }
  };
  // |proj(a) - proj(b)| <= sum_i |w_i| |a_i - b_i| < n tol max(1, |a|) <= n tol 2^(e+1); cells 4 n tol 2^(e+1).
  long long cell_of(double proj, int exponent) const {
    const double width = 4 * n_ * tolerance_ * std::ldexp(1.0, exponent + 1);
    return static_cast<long long>(std::floor(proj / width));
  }

  int n_;
  double tolerance_;
  std::vector<Complex> weights_;
  std::vector<Complex> points_;
  std::unordered_map<Key, std::vector<std::size_t>, KeyHash> cells_;
};

void print_progress(std::size_t done, std::size_t total, double seconds, bool final_line) {
  const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0;
  const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0;
  std::fprintf(stderr, "\rpaths %zu/%zu  %.0f paths/s  ETA %.0f s   %s", done, total, rate, eta,
               final_line ? "\n" : "");
  std::fflush(stderr);
}

// Where the projective total degree's deep endgame decides (TrackerOptions::endgame.deep_decision_radius).
constexpr double kProjectiveDecisionRadius = 1e-24;

}  // namespace

std::uint64_t path_seed(std::uint64_t seed, std::size_t path) {
  return splitmix64(splitmix64(seed) ^ (static_cast<std::uint64_t>(path) * 0xd1b54a32d192ed03ULL));
}

Complex gamma_from_seed(std::uint64_t seed) {
  const double u = static_cast<double>(splitmix64(seed ^ 0x6a09e667f3bcc909ULL) >> 11) * 0x1.0p-53;
  return std::polar(1.0, 2 * std::numbers::pi * u);
}

namespace {

// The pipeline's sink stage: the summary's counts, the distinct set, the caller's sink and the progress
// line, in path order on one thread at a time.
class EndpointTally {
 public:
  EndpointTally(const SolveOptions& options, int n_target, std::size_t num_paths, const EndpointSink& sink,
                SolveSummary& summary, std::chrono::steady_clock::time_point t0)
      : options_(options), distinct_(n_target, options.distinct_tolerance, options.seed), num_paths_(num_paths),
        sink_(sink), summary_(summary), t0_(t0), last_print_(t0) {}

  void operator()(Endpoint& e) {
    ++emitted_;
    const PathResult& r = e.result;
    switch (r.code) {
      case PathCode::success: {
        e.duplicate = !distinct_.insert(r.x);
        double scale = 1, imag = 0;
        for (const Complex& v : r.x) scale = std::max(scale, std::abs(v)), imag = std::max(imag, std::abs(v.imag()));
        e.is_real = imag <= options_.real_tolerance * scale;
        if (!e.duplicate) {
          ++summary_.nonsingular_finite;
          if (e.is_real) ++summary_.real;
        }
        break;
      }
      case PathCode::singular: ++summary_.singular; break;
      case PathCode::at_infinity: ++summary_.at_infinity; break;
      default: ++summary_.failed; break;
    }
    if (r.used_double_double) ++summary_.double_double;
    summary_.steps += static_cast<std::size_t>(r.steps) + static_cast<std::size_t>(r.rejected_steps);
    if (sink_) sink_(e);
    if (options_.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_print_ > std::chrono::seconds(1)) {
        last_print_ = now;
        print_progress(emitted_, num_paths_, std::chrono::duration<double>(now - t0_).count(), false);
      }
    }
  }

 private:
  const SolveOptions& options_;
  DistinctSet distinct_;
  std::size_t num_paths_, emitted_ = 0;
  const EndpointSink& sink_;
  SolveSummary& summary_;
  std::chrono::steady_clock::time_point t0_, last_print_;
};

// One track_paths run as its workers see it: each worker claims paths from the ordered pipeline, tracks
// them its way (one path, four lanes, four in lock-step, or a remote slot) and hands the endpoints back.
class PathWorkers {
 public:
  PathWorkers(const Homotopy& h, const StartSolutionFn& start, const SolveOptions& options,
              concurrency::OrderedPipeline<Endpoint>& pipeline)
      : h_(h), start_(start), options_(options), pipeline_(pipeline), n_(h.num_variables()) {}

  void single();
  void lanes();
  void lockstep();
  void remote(int slot, concurrency::IndexRange reserved, std::size_t max_batch, bool in_lockstep);

 private:
  bool track_one(Tracker& tracker, std::size_t path, std::vector<Complex>& x0, Endpoint& done);
  void deliver(std::size_t path, Endpoint& done) { pipeline_.deliver(path, std::span<Endpoint>(&done, 1)); }
  // The next path, without waiting: nullopt while the reorder window is full.
  std::optional<concurrency::IndexRange> try_claim() { return pipeline_.try_claim(1); }

  const Homotopy& h_;
  const StartSolutionFn& start_;
  const SolveOptions& options_;
  concurrency::OrderedPipeline<Endpoint>& pipeline_;
  int n_;
};

// Tracks path `path` with `tracker` and delivers its endpoint; false (after fail()) on an exception.
bool PathWorkers::track_one(Tracker& tracker, std::size_t path, std::vector<Complex>& x0, Endpoint& done) {
  done.path = path;
  try {
    start_(path, x0.data());
    done.result = tracker.track(x0.data(), options_.start_time ? options_.start_time(path) : Complex(1.0), 0.0);
    h_.finish_endpoint(done.result);
  } catch (...) {
    pipeline_.fail();
    return false;
  }
  deliver(path, done);
  return true;
}

void PathWorkers::single() {
  std::unique_ptr<Tracker> tracker;
  std::vector<Complex> x0(n_);
  Endpoint done;
  try {
    tracker = std::make_unique<Tracker>(h_, options_.tracker);
  } catch (...) {
    return pipeline_.fail();
  }
  for (;;) {
    const concurrency::IndexRange claimed = pipeline_.claim(1);
    if (claimed.empty() || !track_one(*tracker, claimed.first, x0, done)) return;
  }
}

// Four paths side by side on this thread (SolveOptions::lanes). A lane that finds the reorder window full
// goes idle instead of blocking the thread: the path holding the window back may be in one of this
// thread's other lanes. The thread blocks only when all its lanes are idle.
void PathWorkers::lanes() {
  LaneGroup group(n_);
  std::vector<std::unique_ptr<Tracker>> trackers;
  try {
    for (int lane = 0; lane < LaneGroup::kLanes; ++lane)
      trackers.push_back(std::make_unique<Tracker>(h_, options_.tracker, group.solver(lane)));
  } catch (...) {
    return pipeline_.fail();
  }
  auto body = [&](int lane) {
    std::vector<Complex> x0(n_);
    Endpoint done;
    for (;;) {
      const auto claimed = try_claim();
      if (!claimed) {
        group.idle(lane);
        continue;
      }
      if (claimed->empty() || !track_one(*trackers[lane], claimed->first, x0, done)) return;
    }
  };
  try {
    group.run(body, [&] { pipeline_.wait_for_window(); });
  } catch (...) {
    pipeline_.fail();
  }
}

// Four paths a thread in lock-step (SolveOptions::lockstep), with a Tracker for what arrives and what does
// not.
void PathWorkers::lockstep() {
  std::unique_ptr<Tracker> tracker;
  std::unique_ptr<LockstepTracker> lockstep;
  try {
    tracker = std::make_unique<Tracker>(h_, options_.tracker);
    lockstep = std::make_unique<LockstepTracker>(h_, options_.tracker);
  } catch (...) {
    return pipeline_.fail();
  }
  std::size_t path_of[LockstepTracker::kLanes] = {};
  std::vector<Complex> x0(n_);
  Endpoint done;
  bool failed = false;
  LockstepTracker::Callbacks callbacks;
  callbacks.feed = [&](int lane, Complex* x) {
    if (failed) return LockstepTracker::Feed::none;
    const auto claimed = try_claim();
    if (!claimed) return LockstepTracker::Feed::wait;
    if (claimed->empty()) return LockstepTracker::Feed::none;
    try {
      start_(claimed->first, x);
    } catch (...) {
      pipeline_.fail();
      failed = true;
      return LockstepTracker::Feed::none;
    }
    path_of[lane] = claimed->first;
    return LockstepTracker::Feed::path;
  };
  callbacks.done = [&](int lane, const Complex* x, const LockstepTracker::Stop& ended) {
    if (failed) return;
    const std::size_t path = path_of[lane];
    done.path = path;
    try {
      start_(path, x0.data());
      done.result = conclude_lockstep_path(*tracker, x, ended, x0.data());
      h_.finish_endpoint(done.result);
    } catch (...) {
      pipeline_.fail();
      failed = true;
      return;
    }
    deliver(path, done);
  };
  callbacks.wait = [&] { pipeline_.wait_for_window(); };
  try {
    lockstep->run(callbacks);
  } catch (...) {
    pipeline_.fail();
  }
}

// One remote slot: batches of consecutive paths tracked there (PathJob of the same homotopy), the first
// batch claimed before any thread starts.
void PathWorkers::remote(int slot, concurrency::IndexRange reserved, std::size_t max_batch, bool in_lockstep) {
  const auto& ph = static_cast<const ParameterHomotopy&>(h_);
  std::vector<Complex> x0(max_batch * static_cast<std::size_t>(n_));
  std::vector<PathJob> jobs(max_batch);
  std::vector<PathResult> results(max_batch);
  std::vector<Endpoint> done;
  for (bool first_batch = true;; first_batch = false) {
    const concurrency::IndexRange claimed = first_batch ? reserved : pipeline_.claim(max_batch);
    if (claimed.empty()) return;
    const std::size_t count = claimed.size();
    try {
      for (std::size_t k = 0; k < count; ++k) {
        Complex* x = x0.data() + k * static_cast<std::size_t>(n_);
        start_(claimed.first + k, x);
        jobs[k] = {ph.p_start().data(), ph.p_target().data(), ph.gamma(), x};
      }
      options_.remote->track(slot, jobs.data(), count, options_.tracker, in_lockstep, results.data());
    } catch (...) {
      return pipeline_.fail();
    }
    done.resize(count);
    for (std::size_t k = 0; k < count; ++k) {
      done[k].path = claimed.first + k;
      done[k].result = std::move(results[k]);
    }
    pipeline_.deliver(claimed.first, std::span<Endpoint>(done));
  }
}

enum class LocalStrategy { single, lanes, lockstep };

// How the local threads track (SolveOptions::lanes, lockstep): lanes need the dense LU's batch form.
LocalStrategy local_strategy(const Homotopy& h, const SolveOptions& options) {
  const bool use_lanes = options.lanes > 1 && [&] {
    const auto solver = h.make_linear_solver();
    return dynamic_cast<const DenseLU<Complex>*>(solver.get()) != nullptr;
  }();
  if (!use_lanes) return LocalStrategy::single;
  return options.lockstep && h.has_lanes() && !options.start_time ? LocalStrategy::lockstep : LocalStrategy::lanes;
}

}  // namespace

SolveSummary track_paths(const Homotopy& h, std::size_t num_paths, const StartSolutionFn& start,
                         const SolveOptions& options, const EndpointSink& sink) {
  options.tracker.validate();  // here, where it throws to the caller, not in a worker thread
  const auto t0 = std::chrono::steady_clock::now();
  const int num_threads = static_cast<int>(std::min<std::size_t>(concurrency::resolve_threads(options.threads),
                                                                 std::max<std::size_t>(num_paths, 1)));
  // Remote slots take batches of consecutive paths (one round trip per batch); a batch is small enough
  // that the slots and the local threads all stay busy to the end.
  const bool remote_ok = options.remote && dynamic_cast<const ParameterHomotopy*>(&h) && num_paths > 0 && !options.start_time;
  const int num_slots = remote_ok ? options.remote->slots() : 0;
  const std::size_t max_batch =
      std::clamp<std::size_t>(num_paths / (8 * static_cast<std::size_t>(num_threads + num_slots)), 1, 64);
  const std::size_t window =
      std::max<std::size_t>(options.reorder_window, 1) * static_cast<std::size_t>(num_threads + num_slots);

  SolveSummary summary;
  summary.paths = num_paths;
  summary.threads = num_threads;
  EndpointTally tally(options, h.num_target_variables(), num_paths, sink, summary, t0);
  concurrency::OrderedPipeline<Endpoint> pipeline(num_paths, window, std::ref(tally));
  PathWorkers workers(h, start, options, pipeline);
  const LocalStrategy strategy = local_strategy(h, options);
  // Each slot's first batch is claimed before any thread starts: four local lanes a thread claimed every
  // path of a short run before a remote rank's first round trip, and the other ranks got none.
  std::vector<concurrency::IndexRange> reserved(static_cast<std::size_t>(num_slots));
  for (auto& batch : reserved) batch = pipeline.try_claim(max_batch).value_or(concurrency::IndexRange{});
  // Worker 0 is the calling thread; 1 .. num_slots are the remote slots' proxies, then the local threads.
  concurrency::run_workers(
      num_slots + num_threads,
      [&](int w) {
        if (w >= 1 && w <= num_slots) {
          return workers.remote(w - 1, reserved[static_cast<std::size_t>(w - 1)], max_batch,
                                strategy == LocalStrategy::lockstep);
        }
        switch (strategy) {
          case LocalStrategy::single: return workers.single();
          case LocalStrategy::lanes: return workers.lanes();
          case LocalStrategy::lockstep: return workers.lockstep();
        }
      },
      [&] { pipeline.stop(); });
  pipeline.finish();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (options.progress) print_progress(num_paths, num_paths, summary.seconds, true);
  return summary;
}

SolveSummary solve_total_degree(const System& target, const std::vector<Complex>& params,
                                const SolveOptions& options, const EndpointSink& sink) {
  if (options.projective) {
    // A polynomial system is tracked scaled by its coefficients (homotopy/scaling.h), reported unscaled.
    const auto* polynomial = dynamic_cast<const PolynomialSystem*>(&target);
    SystemScaling scaling;
    if (polynomial && options.scale_coefficients)
      scaling = scaling_from_coefficients(polynomial->term_magnitudes(), polynomial->num_variables());
    const bool scaled = !scaling.equation.empty() && !scaling.is_identity();
    const ScaledSystem scaled_target(target, scaling);
    ProjectiveTotalDegreeHomotopy h(scaled ? static_cast<const System&>(scaled_target) : target, params,
                                    gamma_from_seed(options.seed), options.seed);
    if (scaled) h.report_unscaled(target, scaling.variable);
    // Roots the patch reaches only below |t| = 1e-15 (cassou's with |x| ~ 1e4) end singular or at
    // infinity at the usual decision radius; such paths are tracked once more with a deep endgame
    // (TrackerOptions::deep_*): the singular ones always, those at infinity with deep_endgame.
    SolveOptions deep = options;
    if (!(deep.tracker.endgame.deep_decision_radius > 0)) deep.tracker.endgame.deep_decision_radius = kProjectiveDecisionRadius;
    if (options.deep_endgame) deep.tracker.endgame.deep_at_infinity = true;
    return track_paths(
        h, h.num_paths(), [&](std::size_t path, Complex* x) { h.start_solution(path, x); }, deep, sink);
  }
  const TotalDegreeHomotopy h(target, params, gamma_from_seed(options.seed));
  return track_paths(
      h, h.num_paths(), [&](std::size_t path, Complex* x) { h.start_solution(path, x); }, options, sink);
}

SolveSummary solve_parameter_homotopy(const System& system, const std::vector<Complex>& p_start,
                                      const std::vector<Complex>& p_target,
                                      const std::vector<std::vector<Complex>>& start_solutions,
                                      const SolveOptions& options, const EndpointSink& sink) {
  const ParameterHomotopy h(system, p_start, p_target, gamma_from_seed(options.seed));
  const std::size_t n = system.num_variables();
  for (std::size_t k = 0; k < start_solutions.size(); ++k) {
    if (start_solutions[k].size() != n)
      throw std::invalid_argument("parameter homotopy: start solution " + std::to_string(k) + " has " +
                                  std::to_string(start_solutions[k].size()) + " coordinates, the system has " +
                                  std::to_string(n) + " variables");
    for (const Complex& v : start_solutions[k])
      if (!is_finite(v))
        throw std::invalid_argument("parameter homotopy: start solution " + std::to_string(k) + " is not finite");
  }
  return track_paths(
      h, start_solutions.size(),
      [&](std::size_t path, Complex* x) { std::copy(start_solutions[path].begin(), start_solutions[path].end(), x); },
      options, sink);
}

}  // namespace sixbar::homotopy
