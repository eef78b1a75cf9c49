#include "homotopy/solve.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>

#include "homotopy/lane_group.h"
#include "homotopy/lockstep_tracker.h"
#include "homotopy/parameter_homotopy.h"
#include "homotopy/polynomial_system.h"
#include "homotopy/projective_total_degree.h"
#include "homotopy/scaling.h"
#include "homotopy/scalar.h"
#include "homotopy/total_degree.h"
#include "homotopy/worker_threads.h"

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

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? static_cast<int>(hw) : 1;
}

SolveSummary track_paths(const Homotopy& h, std::size_t num_paths, const StartSolutionFn& start,
                         const SolveOptions& options, const EndpointSink& sink) {
  options.tracker.validate();  // here, where it throws to the caller, not in a worker thread
  const auto t0 = std::chrono::steady_clock::now();
  const int n = h.num_variables();             // tracked coordinates
  const int n_target = h.num_target_variables();  // reported ones (Homotopy::finish_endpoint)
  const int num_threads = static_cast<int>(std::min<std::size_t>(resolve_threads(options.threads),
                                                                 std::max<std::size_t>(num_paths, 1)));
  // Remote slots take batches of consecutive paths (one round trip per batch); a batch is small enough
  // that the slots and the local threads all stay busy to the end.
  const auto* parameter_homotopy = dynamic_cast<const ParameterHomotopy*>(&h);
  const int num_slots =
      options.remote && parameter_homotopy && num_paths > 0 && !options.start_time ? options.remote->slots() : 0;
  const std::size_t max_batch =
      std::clamp<std::size_t>(num_paths / (8 * static_cast<std::size_t>(num_threads + num_slots)), 1, 64);
  // The reorder buffer: a ring of `window` slots; a worker takes path i only once i < next + window.
  const std::size_t window =
      std::max<std::size_t>(options.reorder_window, 1) * static_cast<std::size_t>(num_threads + num_slots);
  std::vector<std::optional<Endpoint>> ring(window);
  std::mutex mutex;
  std::condition_variable slot_free;
  std::size_t next_claim = 0, next_emit = 0;
  bool emitting = false, stop = false;
  std::exception_ptr error;

  SolveSummary summary;
  summary.paths = num_paths;
  summary.threads = num_threads;
  DistinctSet distinct(n_target, options.distinct_tolerance, options.seed);
  auto last_print = t0;

  // Called with the lock held by the thread that owns `emitting`; releases it around the sink.
  auto emit_ready = [&](std::unique_lock<std::mutex>& lock) {
    while (next_emit < num_paths && ring[next_emit % window]) {
      Endpoint e = std::move(*ring[next_emit % window]);
      ring[next_emit % window].reset();
      ++next_emit;
      slot_free.notify_all();
      lock.unlock();
      const PathResult& r = e.result;
      switch (r.code) {
        case PathCode::success: {
          e.duplicate = !distinct.insert(r.x);
          double scale = 1, imag = 0;
          for (const Complex& v : r.x) scale = std::max(scale, std::abs(v)), imag = std::max(imag, std::abs(v.imag()));
          e.is_real = imag <= options.real_tolerance * scale;
          if (!e.duplicate) {
            ++summary.nonsingular_finite;
            if (e.is_real) ++summary.real;
          }
          break;
        }
        case PathCode::singular: ++summary.singular; break;
        case PathCode::at_infinity: ++summary.at_infinity; break;
        default: ++summary.failed; break;
      }
      if (r.used_double_double) ++summary.double_double;
      summary.steps += static_cast<std::size_t>(r.steps) + static_cast<std::size_t>(r.rejected_steps);
      try {
        if (sink) sink(e);
      } catch (...) {
        lock.lock();
        if (!error) error = std::current_exception();
        stop = true;
        slot_free.notify_all();
        return;
      }
      if (options.progress) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_print > std::chrono::seconds(1)) {
          last_print = now;
          print_progress(next_emit, num_paths, std::chrono::duration<double>(now - t0).count(), false);
        }
      }
      lock.lock();
    }
  };

  auto fail = [&] {
    std::lock_guard<std::mutex> guard(mutex);
    if (!error) error = std::current_exception();
    stop = true;
    slot_free.notify_all();
  };
  // Claims the next up to `batch` paths (an empty range once all are claimed or on stop).
  auto claimable = [&] { return stop || next_claim >= num_paths || next_claim < next_emit + window; };
  auto claim_locked = [&](std::size_t batch) -> std::pair<std::size_t, std::size_t> {
    if (stop || next_claim >= num_paths) return {0, 0};
    const std::size_t first = next_claim;
    next_claim = std::min({num_paths, first + batch, next_emit + window});
    return {first, next_claim};
  };
  auto claim = [&](std::size_t batch) -> std::pair<std::size_t, std::size_t> {
    std::unique_lock<std::mutex> lock(mutex);
    slot_free.wait(lock, claimable);
    return claim_locked(batch);
  };
  // As claim, without waiting: nullopt while the reorder window is full.
  auto try_claim = [&](std::size_t batch) -> std::optional<std::pair<std::size_t, std::size_t>> {
    std::lock_guard<std::mutex> lock(mutex);
    if (!claimable()) return std::nullopt;
    return claim_locked(batch);
  };
  // Files the endpoints of paths first.. into the ring and emits what is ready.
  auto deliver = [&](std::size_t first, std::vector<Endpoint>& endpoints) {
    std::unique_lock<std::mutex> lock(mutex);
    for (Endpoint& e : endpoints) ring[e.path % window] = std::move(e);
    if (!emitting && first == next_emit) {
      emitting = true;
      emit_ready(lock);
      emitting = false;
    }
  };

  // Tracks path `path` with `tracker` and delivers its endpoint; false (after fail()) on an exception.
  auto track_one = [&](Tracker& tracker, std::size_t path, std::vector<Complex>& x0, std::vector<Endpoint>& done) {
    done[0].path = path;
    try {
      start(path, x0.data());
      done[0].result = tracker.track(x0.data(), options.start_time ? options.start_time(path) : Complex(1.0), 0.0);
      h.finish_endpoint(done[0].result);
    } catch (...) {
      fail();
      return false;
    }
    deliver(path, done);
    return true;
  };

  auto worker = [&]() {
    std::unique_ptr<Tracker> tracker;
    std::vector<Complex> x0(n);
    std::vector<Endpoint> done(1);
    try {
      tracker = std::make_unique<Tracker>(h, options.tracker);
    } catch (...) {
      return fail();
    }
    for (;;) {
      const auto [first, last] = claim(1);
      if (first == last || !track_one(*tracker, first, x0, done)) return;
    }
  };
  // The same with four paths side by side on this thread (SolveOptions::lanes). A lane that finds the
  // reorder window full goes idle instead of blocking the thread: the path holding the window back may be
  // in one of this thread's other lanes. The thread blocks only when all its lanes are idle.
  auto lane_worker = [&]() {
    LaneGroup group(n);
    std::vector<std::unique_ptr<Tracker>> trackers;
    try {
      for (int lane = 0; lane < LaneGroup::kLanes; ++lane)
        trackers.push_back(std::make_unique<Tracker>(h, options.tracker, group.solver(lane)));
    } catch (...) {
      return fail();
    }
    auto body = [&](int lane) {
      std::vector<Complex> x0(n);
      std::vector<Endpoint> done(1);
      for (;;) {
        const auto claimed = try_claim(1);
        if (!claimed) {
          group.idle(lane);
          continue;
        }
        const auto [first, last] = *claimed;
        if (first == last || !track_one(*trackers[lane], first, x0, done)) return;
      }
    };
    auto wait_for_window = [&] {
      std::unique_lock<std::mutex> lock(mutex);
      slot_free.wait(lock, claimable);
    };
    try {
      group.run(body, wait_for_window);
    } catch (...) {
      fail();
    }
  };
  // Four paths a thread in lock-step (SolveOptions::lockstep), with a Tracker for what arrives and what
  // does not.
  auto lockstep_worker = [&]() {
    std::unique_ptr<Tracker> tracker;
    std::unique_ptr<LockstepTracker> lockstep;
    try {
      tracker = std::make_unique<Tracker>(h, options.tracker);
      lockstep = std::make_unique<LockstepTracker>(h, options.tracker);
    } catch (...) {
      return fail();
    }
    std::size_t path_of[LockstepTracker::kLanes] = {};
    std::vector<Complex> x0(n);
    std::vector<Endpoint> done(1);
    bool failed = false;
    LockstepTracker::Callbacks callbacks;
    callbacks.feed = [&](int lane, Complex* x) {
      if (failed) return LockstepTracker::Feed::none;
      const auto claimed = try_claim(1);
      if (!claimed) return LockstepTracker::Feed::wait;
      const auto [first, last] = *claimed;
      if (first == last) return LockstepTracker::Feed::none;
      try {
        start(first, x);
      } catch (...) {
        fail();
        failed = true;
        return LockstepTracker::Feed::none;
      }
      path_of[lane] = first;
      return LockstepTracker::Feed::path;
    };
    callbacks.done = [&](int lane, const Complex* x, const LockstepTracker::Stop& ended) {
      if (failed) return;
      const std::size_t path = path_of[lane];
      done[0].path = path;
      try {
        start(path, x0.data());
        done[0].result = conclude_lockstep_path(*tracker, x, ended, x0.data());
        h.finish_endpoint(done[0].result);
      } catch (...) {
        fail();
        failed = true;
        return;
      }
      deliver(path, done);
    };
    callbacks.wait = [&] {
      std::unique_lock<std::mutex> lock(mutex);
      slot_free.wait(lock, claimable);
    };
    try {
      lockstep->run(callbacks);
    } catch (...) {
      fail();
    }
  };
  const bool use_lanes = options.lanes > 1 && [&] {
    const auto solver = h.make_linear_solver();
    return dynamic_cast<const DenseLU<Complex>*>(solver.get()) != nullptr;
  }();
  const bool use_lockstep = use_lanes && options.lockstep && h.has_lanes() && !options.start_time;
  auto local_worker = [&] { use_lockstep ? lockstep_worker() : use_lanes ? lane_worker() : worker(); };

  // One per remote slot: the same paths, tracked there (PathJob of the same homotopy). Each slot's first
  // batch is claimed before any thread starts: four local lanes a thread claimed every path of a short
  // run before a remote rank's first round trip, and the other ranks got none.
  auto proxy = [&](int slot, std::pair<std::size_t, std::size_t> reserved) {
    std::vector<Complex> x0(max_batch * static_cast<std::size_t>(n));
    std::vector<PathJob> jobs(max_batch);
    std::vector<PathResult> results(max_batch);
    std::vector<Endpoint> done;
    for (bool first_batch = true;; first_batch = false) {
      const auto [first, last] = first_batch ? reserved : claim(max_batch);
      if (first == last) return;
      const std::size_t count = last - first;
      try {
        for (std::size_t k = 0; k < count; ++k) {
          Complex* x = x0.data() + k * static_cast<std::size_t>(n);
          start(first + k, x);
          jobs[k] = {parameter_homotopy->p_start().data(), parameter_homotopy->p_target().data(),
                     parameter_homotopy->gamma(), x};
        }
        options.remote->track(slot, jobs.data(), count, options.tracker, use_lockstep, results.data());
      } catch (...) {
        return fail();
      }
      done.resize(count);
      for (std::size_t k = 0; k < count; ++k) {
        done[k].path = first + k;
        done[k].result = std::move(results[k]);
      }
      deliver(first, done);
    }
  };

  std::vector<std::pair<std::size_t, std::size_t>> reserved(static_cast<std::size_t>(num_slots));
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (auto& batch : reserved) batch = claim_locked(max_batch);
  }
  WorkerThreads threads(num_slots + num_threads - 1, [&] {
    std::lock_guard<std::mutex> guard(mutex);
    stop = true;
    slot_free.notify_all();
  });
  for (int slot = 0; slot < num_slots; ++slot)
    threads.start([&proxy, slot, batch = reserved[static_cast<std::size_t>(slot)]] { proxy(slot, batch); });
  for (int i = 1; i < num_threads; ++i) threads.start(local_worker);
  local_worker();
  threads.join();
  if (error) std::rethrow_exception(error);
  {  // a path finished while another thread was emitting may still wait in the ring
    std::unique_lock<std::mutex> lock(mutex);
    emit_ready(lock);
  }
  if (error) std::rethrow_exception(error);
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
