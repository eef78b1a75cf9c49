#include "synthesis/synthesize.h"

#include <chrono>
#include <stdexcept>

#include "homotopy/parameter_homotopy.h"
#include "mechanism/symmetry.h"
#include "synthesis/cognate_choice.h"
#include "synthesis/final_stretch.h"
#include "synthesis/finite_orbits.h"
#include "synthesis/first_stretch.h"
#include "synthesis/route.h"
#include "synthesis/route_pilot.h"
#include "synthesis/tracking_space.h"

namespace sixbar::synthesis {
namespace {

// The final-stretch passes' results, in the order they ran.
struct FinalPasses {
  QuickPass quick;  // from a task-space set only
  CarefulPass careful;
  RetryPass retry;
  CognatePass cognates;
  LostRetrack lost;
  JumpPass jumps;
  std::size_t retried = 0;  // paths the retry pass took, from the quick and the careful pass
};

// The threads, lanes, progress and remote side of every pass; each pass names its own tracker.
homotopy::SolveOptions base_solve(const SynthesisOptions& options) {
  homotopy::SolveOptions solve;
  solve.threads = options.threads;
  solve.lanes = options.lanes;
  solve.progress = options.progress;
  solve.remote = options.remote;
  return solve;
}

// The final stretch's passes over the paths that reached the middle point, each handing on what it did not
// end finite. From a task-space set the quick pass ends most paths; the careful pass takes the rest (from
// the complete set, every path).
FinalPasses track_final_stretch(const FinalStretchInput& in, const SynthesisOptions& options,
                                const std::vector<std::size_t>& arrived, FiniteOrbits& orbits) {
  const bool task_space = in.task_space;
  const homotopy::TrackerOptions& final_tracker = in.final_tracker;
  FinalPasses p;
  if (task_space) p.quick = quick_pass(in, options.task_space_quick_tracker, options.lockstep, arrived, orbits);
  p.careful = careful_pass(in, final_tracker, task_space ? p.quick.careful : arrived, orbits);
  ShortOfTask short_of_task = p.quick.short_of_task;
  short_of_task += p.careful.short_of_task;
  p.retried = short_of_task.paths.size();
  const homotopy::TrackerOptions retry = retry_tracker(
      final_tracker, task_space ? options.task_space_retry_max_steps : options.retry_max_steps);
  p.retry = retry_pass(in, retry, short_of_task, orbits);
  std::vector<Unresolved> unresolved = std::move(p.careful.unresolved);
  unresolved.insert(unresolved.end(), p.retry.unresolved.begin(), p.retry.unresolved.end());
  p.cognates = cognate_pass(in, retry, cognate_tracker(final_tracker, task_space), std::move(unresolved), orbits);
  const homotopy::TrackerOptions& jump_tracker = task_space ? options.task_space_jump_tracker : options.jump_tracker;
  p.lost = lost_retrack(in, lost_tracker(jump_tracker), p.cognates.unresolved, orbits);
  p.jumps = jump_pass(in, jump_tracker, orbits);
  return p;
}

void summarize(const FirstStretch& first, const FinalPasses& p, bool task_space, SynthesisSummary& s) {
  s.first_retracked = first.retracked;
  s.first_colliding = first.colliding;
  s.first_through_cognates = first.through_cognates;
  s.seconds_first = first.cost.seconds;
  s.steps_first = first.cost.steps;
  PassCost final_cost = p.quick.cost;
  for (const PassCost& c : {p.careful.cost, p.retry.cost, p.cognates.cost, p.lost.cost, p.jumps.cost}) final_cost += c;
  s.seconds_final = final_cost.seconds;
  s.steps_final = final_cost.steps;
  s.double_double = first.cost.double_double + final_cost.double_double;
  s.final_careful = task_space ? p.quick.careful.size() : 0;
  s.final_retried = p.retried;
  s.seconds_final_careful = task_space ? p.careful.cost.seconds : 0;
  s.seconds_final_retries = p.retry.cost.seconds;
  s.seconds_final_cognates = p.cognates.cost.seconds;
  s.seconds_final_jumps = p.jumps.cost.seconds;
  s.seconds_final_lost = p.lost.cost.seconds;
  s.lost_retracked = p.lost.retracked;
  s.lost_rescued = p.lost.rescued;
  s.cognate_rescued = p.cognates.rescued;
  s.jump_retracked = p.jumps.retracked;
  s.duplicate_paths = p.jumps.duplicate_paths;
  s.twins_found = p.jumps.twins_found;
  s.jump_members_tracked = p.jumps.members_tracked;
  s.jumps_found_through_members = p.jumps.found_through_members;
  LostPaths lost = first.lost;
  for (const LostPaths& l : {p.careful.lost, p.retry.lost, p.lost.lost}) lost += l;
  s.at_infinity = lost.at_infinity;
  s.singular = lost.singular;
  s.failed = lost.failed;
}

}  // namespace

void SynthesisOptions::validate() const {
  for (const homotopy::TrackerOptions* t : {&tracker, &first_retry_tracker, &first_tight_tracker, &final_tracker,
                                            &task_space_final_tracker, &task_space_quick_tracker, &jump_tracker,
                                            &task_space_jump_tracker})
    t->validate();
  if (!(final_stretch > 0 && final_stretch < 1))
    throw std::invalid_argument("SynthesisOptions: final_stretch must lie in (0, 1)");
  if (retry_max_steps < 1 || task_space_retry_max_steps < 1)
    throw std::invalid_argument("SynthesisOptions: the retries' step budgets must be positive");
}

SynthesisResult synthesize(const mechanism::Parameters& task, const GenericSet& generic,
                           const SynthesisOptions& options) {
  options.validate();
  const auto started = std::chrono::steady_clock::now();
  const TrackingSpace space(generic);
  const bool task_space = generic.task_space;
  const RoutePilot pilot = pilot_route(task, generic, options);
  const Route route = synthesis_route(generic, task, homotopy::gamma_from_seed(pilot.seed), options.final_stretch);
  const std::vector<std::vector<Complex>> starts = generic.representative_rows();
  const mechanism::StephensonGroupAction group;

  const homotopy::ParameterHomotopy first_stretch(space.system(), route.first_stretch.from, route.first_stretch.to,
                                                  route.first_stretch.gamma);
  FirstStretch first = track_first_stretch(
      {first_stretch, starts, group, options.duplicate_tolerance, base_solve(options)},
      {.first = options.tracker, .lockstep = options.lockstep, .retry = options.first_retry_tracker,
       .tight = options.first_tight_tracker});

  const homotopy::ParameterHomotopy final_stretch(space.system(), route.final_stretch.from, route.final_stretch.to,
                                                  route.final_stretch.gamma);
  // Each path starts the final stretch from the best conditioned member of its cognate triple at the middle
  // point (synthesis/cognate_choice.h): fewer steps than from the member the set stores.
  if (options.best_conditioned_start)
    choose_best_conditioned_cognates(final_stretch, 1.0, first.near, first.arrived, options.threads);
  const homotopy::TrackerOptions& final_tracker = task_space ? options.task_space_final_tracker : options.final_tracker;
  FiniteOrbits orbits(task, final_stretch, final_tracker, options);
  const FinalPasses passes = track_final_stretch(
      {final_stretch, space.system(), route.final_stretch.to, first.near, base_solve(options), final_tracker,
       task_space, options.final_stretch},
      options, first.arrived, orbits);

  SynthesisResult result;
  orbits.move_into(result);
  SynthesisSummary& summary = result.summary;
  summarize(first, passes, task_space, summary);
  summary.paths = starts.size();
  summary.finite_nonsingular = orbits.finite_points();
  summary.physical = result.linkages.size();
  summary.route_seed = pilot.seed;
  summary.route_candidate = pilot.candidate;
  summary.pilot_paths = pilot.paths;
  summary.seconds_pilot = pilot.seconds;
  // The whole call: the passes and what lies between them (the collision scans, the orbit stores).
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace sixbar::synthesis
