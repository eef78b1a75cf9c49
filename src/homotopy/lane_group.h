#pragma once
// Four paths tracked side by side on one thread, their Jacobians factored and their linear systems solved
// together in BatchLU's lanes. Each lane runs its own Tracker on its own fiber (Boost.Context: a
// user-space stack switch of some nanoseconds), and the lane's linear solver suspends the fiber in
// factor() and solve(). The group resumes the lanes in rounds: the solves waiting after a round are done
// in one call and their lanes go on; a factorization waits until every lane still tracking waits for one
// (the lanes then start their next stretch of work in step), and all are done in one call. The
// tracker's logic is untouched and a path's arithmetic is its own lane's (BatchLU agrees with DenseLU bit
// for bit), so a path ends where it would alone. Measured: docs/benchmarks.md, "Ninth session".
#include <functional>
#include <memory>
#include <vector>

#include "homotopy/batch_lu.h"
#include "homotopy/linear_solver.h"

namespace sixbar::homotopy {

class LaneGroup {
 public:
  static constexpr int kLanes = BatchLU::kLanes;
  explicit LaneGroup(int n);
  ~LaneGroup();
  LaneGroup(const LaneGroup&) = delete;
  LaneGroup& operator=(const LaneGroup&) = delete;

  // The linear solver of lane `lane`'s tracker, valid while the group lives. Its factor() may be called
  // only from inside run()'s body for that lane.
  std::unique_ptr<LinearSolver> solver(int lane);

  // Runs body(lane) for the four lanes, each on its own fiber, until all have returned. Inside the body,
  // idle(lane) suspends the lane for one round without a matrix (a lane waiting for work); when every lane
  // still running is idle, all_idle() is called on the calling thread's own stack (block there until work
  // may be there). An exception that escapes a body is rethrown by run() once every lane has returned.
  void run(const std::function<void(int lane)>& body, const std::function<void()>& all_idle);
  void idle(int lane);

 private:
  class LaneSolver;
  struct Fibers;
  bool factor(int lane, const std::complex<double>* a);
  void solve(int lane, std::complex<double>* b);
  void suspend(int lane);

  enum class State { running, factoring, solving, idle, finished };
  BatchLU lu_;
  std::vector<ComplexLanes<kLanes>> rhs_;
  State state_[kLanes];
  bool factored_[kLanes] = {};
  std::unique_ptr<Fibers> fibers_;
};

}  // namespace sixbar::homotopy
