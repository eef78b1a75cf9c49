#pragma once
// The path workers of a monodromy run: a local thread tracks four tasks of one arc at a time in lock-step
// where the system evaluates in lanes, else one at a time (retries and probes one at a time, retries with
// the careful tracker); a remote slot ships batches to another process (homotopy/remote_tracking.h). Both report an
// endpoint as the coordinator needs it: a success only when finite and well conditioned, after the
// orbit's best-conditioned member has been tried for a singular or ill-conditioned one.
#include "homotopy/group_action.h"
#include "homotopy/monodromy.h"
#include "homotopy/monodromy_queue.h"
#include "homotopy/parameter_homotopy.h"
#include "homotopy/path_result.h"
#include "homotopy/system.h"
#include "homotopy/tracker.h"

namespace sixbar::homotopy {

class MonodromyWorkers {
 public:
  // p0, p1: any two parameter points of the system (the homotopy each worker re-points at its tasks).
  MonodromyWorkers(const System& system, const GroupAction* group, const MonodromyOptions& options,
                   const std::vector<Complex>& p0, const std::vector<Complex>& p1, MonodromyQueue& queue)
      : system_(system), group_(group), options_(options), p0_(p0), p1_(p1), queue_(queue),
        n_(system.num_variables()), order_(group ? group->order() : 1) {}

  // Until the queue stops.
  void local();
  // Until the queue stops or the remote side fails (its batch then goes back to the queue).
  void remote(int slot);

 private:
  // Lock-step tracking (MonodromyOptions::lockstep) until the queue stops.
  void local_lockstep(ParameterHomotopy& homotopy, Tracker& tracker, Tracker& careful);
  // One task on its own: its arc set on `homotopy`, tracked, rescued and reported.
  void track_alone(MonodromyTask&& task, ParameterHomotopy& homotopy, Tracker& tracker, Tracker& careful);
  void rescue(PathResult& result, Tracker& refiner) const;
  MonodromyOutcome outcome_of(MonodromyTask&& task, PathResult&& result) const;

  const System& system_;
  const GroupAction* group_;
  const MonodromyOptions& options_;
  const std::vector<Complex>& p0_;
  const std::vector<Complex>& p1_;
  MonodromyQueue& queue_;
  int n_, order_;
};

}  // namespace sixbar::homotopy
