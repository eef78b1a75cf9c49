#include "homotopy/monodromy_workers.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "homotopy/lockstep_tracker.h"
#include "homotopy/remote_tracking.h"

namespace sixbar::homotopy {

// An endpoint that is singular, or worse conditioned than max_condition, in the coordinates the path
// arrived in may be a nonsingular solution seen through a badly scaled member of its orbit (the group
// maps are nonlinear: measured on the Stephenson II set, a solution of condition 7e7 whose arriving
// member had 3e14). The best-conditioned member that Newton refines to a success stands for the orbit.
// `refiner` tracks the task's homotopy (t = 0 is the arrival node).
void MonodromyWorkers::rescue(PathResult& result, Tracker& refiner) const {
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
MonodromyOutcome MonodromyWorkers::outcome_of(MonodromyTask&& task, PathResult&& result) const {
  MonodromyOutcome outcome{std::move(task), false, {}};
  if (is_success(result.code) && result.condition < options_.max_condition &&
      static_cast<int>(result.x.size()) == n_) {
    outcome.ok = std::all_of(result.x.begin(), result.x.end(),
                             [](const Complex& v) { return std::isfinite(v.real()) && std::isfinite(v.imag()); });
    outcome.x = std::move(result.x);
  }
  return outcome;
}

void MonodromyWorkers::track_alone(MonodromyTask&& task, ParameterHomotopy& homotopy, Tracker& tracker,
                                   Tracker& careful) {
  homotopy.set_parameters(task.p_from, task.p_to, task.gamma);
  PathResult result = (task.retry ? careful : tracker).track(task.x.data());
  rescue(result, careful);
  queue_.finish(outcome_of(std::move(task), std::move(result)));
}

void MonodromyWorkers::local() {
  ParameterHomotopy homotopy(system_, p0_, p1_, Complex(1.0));
  Tracker tracker(homotopy, options_.tracker);
  Tracker careful(homotopy, options_.retry_tracker);
  if (options_.lockstep && homotopy.has_lanes()) return local_lockstep(homotopy, tracker, careful);
  while (std::optional<MonodromyTask> task = queue_.take()) track_alone(std::move(*task), homotopy, tracker, careful);
}

// The lanes hold paths of one arc: an empty lane takes the next queued task of that arc, and only once
// every lane is empty does the thread wait for any task and point the homotopy at its arc. Retries and
// probes (each probe its own arc) are tracked alone as they come. Each lane's path is its own arithmetic,
// so a path's result does not depend on the lanes beside it (LockstepTracker).
void MonodromyWorkers::local_lockstep(ParameterHomotopy& homotopy, Tracker& tracker, Tracker& careful) {
  LockstepTracker lockstep(homotopy, options_.tracker);
  std::optional<MonodromyTask> lane_task[LockstepTracker::kLanes];
  int in_use = 0;
  const Complex* arc_from = nullptr;  // the lanes' arc, as the tasks address it
  const Complex* arc_to = nullptr;
  Complex arc_gamma = 1.0;
  LockstepTracker::Callbacks callbacks;
  callbacks.feed = [&](int lane, Complex* x) {
    std::optional<MonodromyTask> task;
    if (in_use > 0) {
      task = queue_.take_on_arc(arc_from, arc_to, arc_gamma);
      if (!task) return LockstepTracker::Feed::wait;
    } else {
      for (;;) {
        task = queue_.take();
        if (!task) return LockstepTracker::Feed::none;
        if (!task->retry && task->edge != kProbeEdge) break;
        track_alone(std::move(*task), homotopy, tracker, careful);
      }
      homotopy.set_parameters(task->p_from, task->p_to, task->gamma);
      arc_from = task->p_from, arc_to = task->p_to, arc_gamma = task->gamma;
    }
    std::copy(task->x.begin(), task->x.end(), x);
    lane_task[lane] = std::move(task);
    ++in_use;
    return LockstepTracker::Feed::path;
  };
  callbacks.done = [&](int lane, const Complex* x, const LockstepTracker::Stop& stop) {
    MonodromyTask task = std::move(*lane_task[lane]);
    lane_task[lane].reset();
    --in_use;
    PathResult result = conclude_lockstep_path(tracker, x, stop, task.x.data());
    rescue(result, careful);
    queue_.finish(outcome_of(std::move(task), std::move(result)));
  };
  callbacks.wait = [] {};  // not reached: with every lane empty, feed waits in take()
  lockstep.run(callbacks);
}

void MonodromyWorkers::remote(int slot) {
  std::vector<MonodromyTask> batch;
  std::vector<PathJob> jobs;
  std::vector<PathResult> results;
  std::vector<MonodromyOutcome> outcomes;
  const std::size_t size = std::max<std::size_t>(1, options_.remote_batch);
  ParameterHomotopy homotopy(system_, p0_, p1_, Complex(1.0));  // for rescue() only
  Tracker refiner(homotopy, options_.retry_tracker);
  while (queue_.take_batch(size, batch)) {
    if (batch.empty()) continue;
    jobs.clear();
    for (const MonodromyTask& task : batch) jobs.push_back({task.p_from, task.p_to, task.gamma, task.x.data()});
    results.assign(batch.size(), PathResult{});
    try {
      options_.remote->track(slot, jobs.data(), jobs.size(), options_.tracker, false, results.data());
    } catch (const std::exception&) {
      queue_.give_back(batch);
      return;
    }
    outcomes.clear();
    for (std::size_t i = 0; i < batch.size(); ++i) {
      homotopy.set_parameters(batch[i].p_from, batch[i].p_to, batch[i].gamma);
      rescue(results[i], refiner);
      outcomes.push_back(outcome_of(std::move(batch[i]), std::move(results[i])));
    }
    queue_.finish(outcomes);
  }
}

}  // namespace sixbar::homotopy
