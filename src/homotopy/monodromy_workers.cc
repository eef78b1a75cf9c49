#include "homotopy/monodromy_workers.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "homotopy/parameter_homotopy.h"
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

void MonodromyWorkers::local() {
  ParameterHomotopy homotopy(system_, p0_, p1_, Complex(1.0));
  Tracker tracker(homotopy, options_.tracker);
  Tracker careful(homotopy, options_.retry_tracker);
  while (std::optional<MonodromyTask> task = queue_.take()) {
    homotopy.set_parameters(task->p_from, task->p_to, task->gamma);
    PathResult result = (task->retry ? careful : tracker).track(task->x.data());
    rescue(result, careful);
    queue_.finish(outcome_of(std::move(*task), std::move(result)));
  }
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
