// The monodromy's local workers in lock-step (MonodromyOptions::lockstep) on the Stephenson II system,
// whose evaluation runs in lanes: every queued task comes back exactly once, on the arc it was queued for,
// at a solution of the system there, and at the point the one-at-a-time workers reach; retries and probes
// among them are tracked too.
#include <algorithm>
#include <chrono>
#include <map>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "homotopy/monodromy_queue.h"
#include "homotopy/monodromy_workers.h"
#include "mechanism/linkage.h"
#include "mechanism/symmetry.h"
#include "mechanism/synthesis_system.h"
#include "synthesis/generic_set.h"
#include "synthesis/start_pair.h"

namespace sixbar::synthesis {
namespace {

using homotopy::Complex;
using homotopy::MonodromyOutcome;
using homotopy::MonodromyQueue;
using homotopy::MonodromyTask;

struct Arc {
  std::vector<Complex> from, to;
  Complex gamma;
};

// The twelve tasks: the six orbit members of a start solution at p0, each along two arcs (p0 -> p1 and
// p0 -> p2), interleaved as the coordinator queues them (arc 0, arc 1, arc 0, ...). Task 5 is a
// retry and task 8 a probe.
std::vector<MonodromyTask> tasks_on_two_arcs(const StartPair& start, const std::vector<Arc>& arcs) {
  const mechanism::StephensonGroupAction group;
  std::vector<Complex> orbit(mechanism::kOrbitValues);
  EXPECT_TRUE(group.orbit(start.x.data(), orbit.data()));
  std::vector<MonodromyTask> tasks;
  for (int k = 0; k < mechanism::kOrbitSize; ++k)
    for (std::size_t a = 0; a < arcs.size(); ++a) {
      MonodromyTask t;
      t.edge = static_cast<int>(a);
      t.from = 0;
      t.solution = tasks.size();  // the task's own number, to match outcomes
      t.x.assign(orbit.begin() + mechanism::kNumUnknowns * k, orbit.begin() + mechanism::kNumUnknowns * (k + 1));
      t.p_from = arcs[a].from.data();
      t.p_to = arcs[a].to.data();
      t.gamma = arcs[a].gamma;
      tasks.push_back(std::move(t));
    }
  tasks[5].retry = true;
  tasks[8].edge = homotopy::kProbeEdge;
  return tasks;
}

// The outcomes of `tasks` tracked by `threads` local workers, keyed by task number.
std::map<std::size_t, MonodromyOutcome> run_workers(std::vector<MonodromyTask> tasks, const Arc& any, bool lockstep,
                                                    int threads) {
  const mechanism::SynthesisSystem system;
  homotopy::MonodromyOptions options;
  options.tracker = GenericSetOptions::monodromy_tracker_options();
  options.lockstep = lockstep;
  MonodromyQueue queue;
  const std::size_t count = tasks.size();
  for (MonodromyTask& t : tasks)
    queue.push(std::move(t), t.retry ? MonodromyQueue::Place::retry : MonodromyQueue::Place::back);
  homotopy::MonodromyWorkers workers(system, nullptr, options, any.from, any.to, queue);
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back([&] { workers.local(); });
  std::map<std::size_t, MonodromyOutcome> out;
  std::size_t returned = 0;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (returned < count && std::chrono::steady_clock::now() < give_up)
    for (MonodromyOutcome& o : queue.outcomes(std::chrono::milliseconds(50))) {
      ++returned;
      out.emplace(o.task.solution, std::move(o));
    }
  queue.stop();
  for (std::thread& t : pool) t.join();
  EXPECT_EQ(returned, count) << "every task comes back exactly once";
  EXPECT_TRUE(queue.idle());
  return out;
}

TEST(MonodromyLockstep, EveryTaskReturnsOnceAtTheSolutionTheSingleTrackerReaches) {
  const StartPair start = random_start_pair(11);
  std::mt19937_64 rng(3);
  const std::vector<Complex> p1 = random_stephenson_parameters(rng), p2 = random_stephenson_parameters(rng);
  const std::vector<Arc> arcs = {{start.parameters, p1, Complex(0.6, 0.8)}, {start.parameters, p2, Complex(-0.28, 0.96)}};
  const std::vector<MonodromyTask> tasks = tasks_on_two_arcs(start, arcs);
  const auto single = run_workers(tasks, arcs[0], false, 1);
  const mechanism::SynthesisSystem system;
  for (const int threads : {1, 2}) {
    const auto lanes = run_workers(tasks, arcs[0], true, threads);
    ASSERT_EQ(lanes.size(), tasks.size());
    int ok = 0;
    for (const auto& [id, o] : lanes) {
      const MonodromyOutcome& s = single.at(id);
      EXPECT_EQ(o.task.edge, tasks[id].edge) << "task " << id;
      EXPECT_EQ(o.task.p_to, tasks[id].p_to) << "task " << id;
      EXPECT_EQ(o.ok, s.ok) << "task " << id;
      if (!o.ok || !s.ok) continue;
      ++ok;
      // At a solution of F(x; p) at the arc's end, and the one the single tracker reached.
      std::vector<Complex> f(mechanism::kNumUnknowns);
      system.evaluate(o.x.data(), arcs[static_cast<std::size_t>(id) % 2].to.data(), f.data(), nullptr, nullptr);
      double residual = 0, scale = 1, distance = 0;
      for (int i = 0; i < mechanism::kNumUnknowns; ++i) {
        residual = std::max(residual, std::abs(f[i]));
        scale = std::max(scale, std::abs(o.x[i]));
        distance = std::max(distance, std::abs(o.x[i] - s.x[i]));
      }
      EXPECT_LT(residual, 1e-8 * scale * scale * scale) << "task " << id;
      EXPECT_LT(distance, 1e-8 * scale) << "task " << id;
    }
    EXPECT_GE(ok, 10) << "generic arcs: nearly every path arrives";
  }
}

}  // namespace
}  // namespace sixbar::synthesis
