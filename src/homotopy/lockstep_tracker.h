#pragma once
// Four paths of one homotopy tracked in lock-step on one thread, every operation done for the four at
// once in lanes: the evaluation (Homotopy::evaluate_lanes, its Jacobian written straight into BatchLU's
// lanes), the factorization and the solves. Each lane follows Tracker's steps (TrackerOptions): an RK4
// predictor whose first stage reuses the corrector's factorization, a chord corrector, the step from the
// first update. It tracks the whole segment t = 1 -> 0 and nothing else: no endgame and no tests for
// infinity, for homotopies whose paths end at nonsingular points (a parameter homotopy between generic
// parameters: the first stretch of synthesis). The caller refines and classifies what arrives at t = 0
// (Tracker::refine) and tracks again with Tracker, which has the endgame and the double-double pass, what
// stops on the way. LaneGroup runs four Trackers on fibers that meet only to factor and solve, and each
// evaluates alone (two of its lane groups for ten positions); here no lane waits for another and a path
// costs a quarter of one evaluation of five full groups (docs/benchmarks.md, "Fifteenth session").
#include <functional>
#include <vector>

#include "homotopy/batch_lu.h"
#include "homotopy/homotopy.h"
#include "homotopy/tracker.h"

namespace sixbar::homotopy {

class LockstepTracker {
 public:
  static constexpr int kLanes = BatchLU::kLanes;

  // Whether `options` ask for nothing this tracker lacks: the tests for infinity off (stop_norm,
  // large_norm and divergence_test_norm infinite) and no double-double residuals
  // (residual_refinement_below 0). The endgame options are not used.
  static bool supports(const TrackerOptions& options);

  // The homotopy must outlive the tracker; options must pass supports() (else std::invalid_argument).
  LockstepTracker(const Homotopy& h, const TrackerOptions& options);

  enum class Feed { path, wait, none };
  struct Callbacks {
    // A new path for `lane`, its start (at t = 1) written into x: path; no path now: wait; none any more:
    // none.
    std::function<Feed(int lane, Complex* x)> feed;
    // The path in `lane` ended, at t = 0 with x (arrived) or stopped on the way at x, after `steps`
    // accepted and `rejected` rejected steps. The lane is fed again afterwards.
    std::function<void(int lane, bool arrived, const Complex* x, int steps, int rejected)> done;
    // Every lane is empty and feed said wait: block until a path may be there.
    std::function<void()> wait;
  };
  // Tracks until feed has said none for every lane and no path is left in one.
  void run(const Callbacks& callbacks);

 private:
  using Lanes = ComplexLanes<kLanes>;
  using Vector = Lanes::Vector;
  // The velocity dx/dt = -(dH/dx)^{-1} dH/dt at (p, t) in out, for the lanes in `lanes`; returns those
  // whose factorization succeeded and whose velocity is finite.
  unsigned velocity(const Lanes* p, const Lanes& t, Lanes* out, unsigned lanes);
  // The chord corrector on xp at t for `lanes`; returns those that converged, their first update in first.
  unsigned correct(const Lanes& t, unsigned lanes, Vector& first);
  // max_k |v_k|^2 / w2_k per lane, the square root taken; infinite where not finite.
  Vector wnorm(const Lanes* v) const;

  const Homotopy& h_;
  TrackerOptions o_;
  int n_;
  BatchLU lu_;
  std::vector<Lanes> x_, xp_, k1_, k2_, k3_, k4_, dx_, h_val_, ht_, ht_corrector_;
  std::vector<Vector> w2_;
};

}  // namespace sixbar::homotopy
