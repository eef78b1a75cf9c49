#include "synthesis/task_space_set.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "concurrency/thread_count.h"
#include "homotopy/monodromy.h"
#include "mechanism/symmetry.h"
#include "mechanism/task_positions.h"
#include "mechanism/task_space_system.h"
#include "homotopy/parameter_homotopy.h"
#include "homotopy/solve.h"
#include "homotopy/tracker.h"
#include "synthesis/start_pair.h"
#include "synthesis/task_space_start.h"

namespace sixbar::synthesis {
namespace {

// The monodromy within the task space: the graph's other nodes are random points of the task space (e = 0),
// drawn as the base point is.
homotopy::MonodromyOptions task_space_monodromy_options(const GenericSetOptions& options) {
  homotopy::MonodromyOptions mono = monodromy_options(options);
  mono.random_parameters = [](std::mt19937_64& rng) {
    std::vector<Complex> w = random_task_space_point(rng());
    w.resize(mechanism::kNumParameters, Complex(0.0));
    return w;
  };
  return mono;
}

// The first solutions at the base point w: start pairs of their own points of the task space, each tracked
// there with the tracker's defaults (careful steps) until kStartPaths of them arrive. The monodromy
// dedupes them modulo the group.
constexpr int kStartPaths = 4, kStartAttempts = 32;
std::vector<std::vector<Complex>> starts_at_base(const mechanism::TaskSpaceSystem& system, const std::vector<Complex>& w,
                                                 std::uint64_t seed) {
  std::vector<std::vector<Complex>> starts;
  std::mt19937_64 rng(seed ^ 0x7a5c5e7ULL);
  for (int attempt = 0; attempt < kStartAttempts && static_cast<int>(starts.size()) < kStartPaths; ++attempt) {
    const StartPair pair = random_task_space_start_pair(rng());
    const homotopy::ParameterHomotopy h(system, pair.parameters, w, homotopy::gamma_from_seed(rng()));
    homotopy::Tracker tracker(h);
    const homotopy::PathResult r = tracker.track(pair.x.data());
    if (homotopy::is_success(r.code)) starts.push_back(r.x);
  }
  if (starts.empty()) throw std::runtime_error("no start pair of the task space reached its base point");
  return starts;
}

// Q_j of equally spaced task positions, e^{2 pi i j / 11}: the default of task selection.
Complex equally_spaced_q(int j) { return std::polar(1.0, 2 * std::numbers::pi * j / mechanism::kTaskPositions); }

// The set's point for `seed`, in SynthesisSystem's parameters: one function, so that the derived and the
// direct set of one seed share it by construction. Its Q_j are equally_spaced_q: from there a synthesis
// route to such a task moves the S_j alone (the first stretch 64.7 instead of 92.0 steps a path over the
// 20 planted tasks; docs/benchmarks.md).
std::vector<Complex> base_point(std::uint64_t seed) {
  std::vector<Complex> u = random_task_space_point(seed);
  for (int j = 1; j <= mechanism::kPositions; ++j) u[static_cast<std::size_t>(mechanism::index_Q(j))] = equally_spaced_q(j);
  return mechanism::embed_task_space(u.data());
}

}  // namespace

std::vector<Complex> random_task_space_point(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Complex> u = random_stephenson_parameters(rng);  // its first 20 draws: Q_1..Q_10, S_1..S_10
  u.resize(mechanism::kTaskSpaceDimension);
  return u;
}

bool at_equally_spaced_base(const GenericSet& set) {
  if (!set.task_space || set.parameters.size() != static_cast<std::size_t>(mechanism::kNumParameters)) return false;
  for (int j = 1; j <= mechanism::kPositions; ++j)
    if (!(std::abs(set.parameters[static_cast<std::size_t>(mechanism::index_Q(j))] - equally_spaced_q(j)) <= 1e-12))
      return false;
  return true;
}

GenericSet derive_task_space_set(const GenericSet& full, const TaskSpaceSetOptions& options) {
  if (full.task_space) throw std::invalid_argument("derive_task_space_set: the set is a task-space set already");
  const std::vector<Complex> p = base_point(options.seed);
  mechanism::Parameters point{};
  std::copy(p.begin(), p.end(), point.begin());

  SynthesisOptions synthesis;
  synthesis.threads = options.threads;
  synthesis.seed = options.seed;
  synthesis.progress = options.progress;
  synthesis.remote = options.remote;
  synthesis.keep_finite = true;
  SynthesisResult result = synthesize(point, full, synthesis);
  const SynthesisSummary& s = result.summary;

  GenericSet set;
  set.parameters = p;
  set.task_space = true;
  set.representatives = std::move(result.finite);
  const bool clean = s.failed == 0 && s.singular == 0 && s.duplicate_paths == 0;
  set.status = clean ? full.status : GenericSetStatus::kIncomplete;
  set.statistics.derivation = DerivationStatistics{full.orbits(), full.status,     s.paths,
                                                   s.finite_nonsingular, s.at_infinity, s.singular,
                                                   s.failed,       s.duplicate_paths, s.double_double,
                                                   s.seconds,      options.seed};
  return set;
}

GenericSet compute_task_space_set(const GenericSetOptions& options) {
  const mechanism::TaskSpaceSystem system;
  const mechanism::StephensonGroupAction group;
  homotopy::MonodromyOptions mono = task_space_monodromy_options(options);
  // Probes for the capture-recapture estimate: solutions drawn independently of the graph, any of which
  // that is new joins it (so a second monodromy component would be entered too; docs/generic-set.md).
  mono.random_start_pair = [](std::mt19937_64& rng, std::vector<Complex>& x, std::vector<Complex>& w) {
    StartPair pair = random_task_space_start_pair(rng());
    x = std::move(pair.x);
    w = std::move(pair.parameters);
  };
  const std::vector<Complex> p = base_point(options.seed);  // derive_task_space_set's for the same seed
  const std::vector<Complex> w = mechanism::task_space_coordinates(p);
  const std::vector<std::vector<Complex>> starts =
      options.resume ? std::vector<std::vector<Complex>>{} : starts_at_base(system, w, options.seed);
  const homotopy::MonodromyResult result = homotopy::solve_monodromy(system, w, starts, &group, mono, options.resume);
  GenericSet set;
  set.parameters = p;
  set.task_space = true;
  set.representatives = result.representatives;
  set.status = generic_set_status(result.status);
  set.estimated_orbits = result.statistics.estimated_orbits;
  set.statistics.monodromy = monodromy_run_statistics(result, options);
  return set;
}

GenericSet close_task_space_set(const GenericSet& set, const GenericSetOptions& options) {
  if (!set.task_space) throw std::invalid_argument("close_task_space_set: not a task-space set");
  const mechanism::TaskSpaceSystem system;
  const mechanism::StephensonGroupAction group;
  GenericSetOptions used = options;
  used.target_orbits = 0;
  homotopy::MonodromyOptions mono = task_space_monodromy_options(used);
  // Resumed, the checkpoint holds the orbits, and its base point must be the set's.
  const std::vector<std::vector<Complex>> starts =
      options.resume ? std::vector<std::vector<Complex>>{} : set.representative_rows();
  const homotopy::MonodromyResult result = homotopy::solve_monodromy(
      system, mechanism::task_space_coordinates(set.parameters), starts, &group, mono, options.resume);
  // A set written by an interrupted closing (the partial set, status budget_exhausted) keeps the count
  // its closing began with; resumed from it, orbits_before is still that count.
  const bool partial = options.resume && set.statistics.closing.has_value();
  const std::size_t orbits_before = partial ? set.statistics.closing->orbits_before : set.orbits();
  GenericSet closed = set;
  closed.representatives = result.representatives;
  closed.status = generic_set_status(result.status);
  closed.estimated_orbits = result.statistics.estimated_orbits;
  closed.statistics.closing = ClosingStatistics{orbits_before,
                                                closed.orbits(),
                                                result.statistics.paths_tracked,
                                                result.statistics.paths_failed,
                                                result.statistics.verification_loops_done,
                                                result.statistics.seconds};
  return closed;
}

}  // namespace sixbar::synthesis
