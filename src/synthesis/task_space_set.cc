#include "synthesis/task_space_set.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "homotopy/monodromy.h"
#include "mechanism/symmetry.h"
#include "mechanism/task_space_system.h"
#include "synthesis/start_pair.h"

namespace sixbar::synthesis {

std::vector<Complex> random_task_space_point(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Complex> u = random_stephenson_parameters(rng);  // its first 20 draws: Q_1..Q_10, S_1..S_10
  u.resize(mechanism::kTaskSpaceDimension);
  return u;
}

GenericSet derive_task_space_set(const GenericSet& full, const TaskSpaceSetOptions& options) {
  if (full.task_space) throw std::invalid_argument("derive_task_space_set: the set is a task-space set already");
  const std::vector<Complex> u = random_task_space_point(options.seed);
  const std::vector<Complex> p = mechanism::embed_task_space(u.data());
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

GenericSet close_task_space_set(const GenericSet& set, const GenericSetOptions& options) {
  if (!set.task_space) throw std::invalid_argument("close_task_space_set: not a task-space set");
  const mechanism::TaskSpaceSystem system;
  const mechanism::StephensonGroupAction group;
  GenericSetOptions used = options;
  used.target_orbits = 0;
  homotopy::MonodromyOptions mono = monodromy_options(used);
  // The graph's other nodes: random points of the task space (e = 0), as the set's own point was drawn.
  mono.random_parameters = [](std::mt19937_64& rng) {
    std::vector<Complex> w = random_task_space_point(rng());
    w.resize(mechanism::kNumParameters, Complex(0.0));
    return w;
  };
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
