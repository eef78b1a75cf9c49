#pragma once
// Four paths of one homotopy tracked in lock-step on one thread, every operation done for the four at
// once in lanes: the evaluation (Homotopy::evaluate_lanes, its Jacobian written straight into BatchLU's
// lanes), the factorization and the solves. Each lane follows Tracker's steps (TrackerOptions, and the
// step rule both share, homotopy/step_rule.h): an RK4 predictor whose first stage reuses the corrector's
// factorization, a chord corrector, the step from the first update. It does the plain part of a path
// only, from t = 1 towards t = 0, and hands a path back where Tracker would do more than that:
// - past the norm where Tracker's tests for infinity begin (the least of TrackerOptions::divergence's
//   stop_norm, large_norm and test_norm), after the accepted step that crossed it: handed back, for
//   Tracker::resume to go on from there;
// - where its tracking in double fails as Tracker's would (min_step, max_steps, max_noisy_rejections, a
//   start that cannot be factored): failed, with Tracker's code, for Tracker::after_failure (the
//   double-double pass).
// Round-off in the corrector is met as Tracker meets it (residual_refinement_below): from then on that
// lane's residuals are evaluated in double-double, one lane at a time, and the rest stays in lanes. There
// is no endgame: a path goes straight to t = 0, as Tracker's does at a nonsingular endpoint, and the caller
// refines and classifies it there (conclude_lockstep_path, below). LaneGroup runs four Trackers on fibers
// that meet only to factor and solve, each evaluating alone (two lane groups for ten positions); here no
// lane waits for another, and an evaluation of the Stephenson II system costs a path a quarter of five
// full groups (docs/benchmarks.md, "Fifteenth session").
#include <functional>
#include <vector>

#include "homotopy/batch_lu.h"
#include "homotopy/homotopy.h"
#include "homotopy/path_result.h"
#include "homotopy/tracker.h"

namespace sixbar::homotopy {

class LockstepTracker {
 public:
  static constexpr int kLanes = BatchLU::kLanes;

  // The homotopy must outlive the tracker. The endgame's options are not used.
  LockstepTracker(const Homotopy& h, const TrackerOptions& options);

  enum class Feed { path, wait, none };
  enum class Ending { arrived, handed_back, failed };
  // Where and how a path ended: at t (0 when it arrived), with Tracker's code when it failed, after
  // `steps` accepted and `rejected` rejected steps; the step it would have taken next (in |t|) and whether
  // its residuals were in double-double, for Tracker::resume.
  struct Stop {
    Ending ending;
    Complex t;
    PathCode code;
    int steps, rejected;
    double step;
    bool noisy;
  };
  struct Callbacks {
    // A new path for `lane`, its start (at t = 1) written into x: path; no path now: wait; none any more:
    // none.
    std::function<Feed(int lane, Complex* x)> feed;
    // The path in `lane` ended at x (see Stop). The lane is fed again afterwards.
    std::function<void(int lane, const Complex* x, const Stop& stop)> done;
    // Every lane is empty and feed said wait: block until a path may be there.
    std::function<void()> wait;
  };
  // Tracks until feed has said none for every lane and no path is left in one.
  void run(const Callbacks& callbacks);

 private:
  using Lanes = ComplexLanes<kLanes>;
  using Vector = Lanes::Vector;
  // One run's lanes: which hold a path and have their first stage, and each lane's place s along t = 1 -> 0,
  // its next step, its counts; xl is one lane's point, unpacked.
  struct Run {
    unsigned active = 0, have_k1 = 0;
    double s[kLanes] = {}, step[kLanes] = {};
    int steps[kLanes] = {}, rejected[kLanes] = {}, noisy_rejected[kLanes] = {};
    std::vector<Complex> xl;
  };
  // One lock-step's proposal per lane (its fraction of the segment, whether it ends it) and first updates.
  struct Step {
    double hs[kLanes];
    bool last[kLanes];
    Vector first;
  };
  bool admit(const Callbacks& cb, Run& r, bool& waiting);
  void first_stages(const Callbacks& cb, Run& r, unsigned need);
  unsigned advance(Run& r, Step& p);
  void settle(const Callbacks& cb, Run& r, const Step& p, unsigned accepted);
  void end_lane(const Callbacks& cb, Run& r, int lane, Ending ending, PathCode code = PathCode::success);
  // The velocity dx/dt = -(dH/dx)^{-1} dH/dt at (p, t) in out, for the lanes in `lanes`; returns those
  // whose factorization succeeded and whose velocity is finite.
  unsigned velocity(const Lanes* p, const Lanes& t, Lanes* out, unsigned lanes);
  // The chord corrector on xp at t for `lanes`; returns those that converged, their first update in first.
  // Lanes that meet round-off join noisy_ (Tracker's correct()).
  unsigned correct(const Lanes& t, unsigned lanes, Vector& first);
  // h_val_'s lane `lane` := H(xp_, t) of that lane in double-double, rounded.
  void residual_in_double_double(int lane, Complex t);
  // max_k |v_k|^2 / w2_k per lane, the square root taken; infinite where not finite.
  Vector wnorm(const Lanes* v) const;

  const Homotopy& h_;
  TrackerOptions o_;
  double handoff_norm_;  // |x|_inf beyond which Tracker's tests for infinity take over
  int n_;
  BatchLU lu_;
  std::vector<Lanes> x_, xp_, k1_, k2_, k3_, k4_, dx_, h_val_, ht_, ht_corrector_;
  std::vector<Vector> w2_;
  std::vector<ComplexDD> x_dd_, h_dd_;
  unsigned noisy_ = 0;  // lanes whose residuals are in double-double (Tracker's `noisy`)
};

// The result of a path the lock-step tracker ended at x with `stop`, as track_paths reports it
// (SolveOptions::lockstep), `tracker` being a Tracker of the same homotopy and options and x_start the
// path's start at t = 1: an arrival refined by Tracker::refine and, if that finds no nonsingular endpoint,
// the whole path tracked again by Tracker::track (its endgame may end it elsewhere); a hand-back continued
// by Tracker::resume; a failure concluded by Tracker::after_failure. The steps add up.
PathResult conclude_lockstep_path(Tracker& tracker, const Complex* x, const LockstepTracker::Stop& stop,
                                  const Complex* x_start);

}  // namespace sixbar::homotopy
