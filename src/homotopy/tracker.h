#pragma once
// The path tracker (docs/equations.md §7): adaptive RK4 predictor, Newton corrector in a weighted (scaled) norm,
// step-size control from the corrector's first update, an endgame near t_end (valuation test for paths
// that diverge, Cauchy integral for singular endpoints), a second pass in double-double for paths that fail
// in double, and a final Newton refinement that reports residual and condition number for every endpoint.
#include <complex>
#include <limits>
#include <memory>

#include "homotopy/homotopy.h"
#include "homotopy/path_result.h"

namespace sixbar::homotopy {

struct TrackerOptions {
  // Step control (the step is a fraction of the current segment; t moves on straight segments).
  double initial_step = 0.05;
  double max_step = 0.25;
  double min_step = 1e-14;         // relative to |t_start - t_end|
  int max_steps = 20000;           // accepted + rejected steps per path, endgame included
  // Corrector.
  int max_newton_iterations = 5;  // chord updates per corrector call (one factorization)
  double newton_tolerance = 1e-9;  // weighted norm: max_i |dx_i| / max(1, |x_i|)
  double max_first_correction = 1e-2;  // larger first Newton updates are rejected (path-jumping guard)
  double predictor_target = 1e-4;      // the first Newton update the step control aims for
  // When the double corrector stalls at the level of round-off (updates below residual_refinement_below
  // that no longer contract), its residual is evaluated in double-double for the rest of that correction,
  // with the double Jacobian kept: a noise-limited point then converges as far as the conditioning allows
  // (iterative refinement), where tracking in double alone would shrink the step to nothing. Degree-8
  // terms of size |x|^8 make this the common failure of the Stephenson II paths near a real task. 0: off.
  double residual_refinement_below = 0;
  // Updates that stop contracting while both they and the one before are below this are round-off, and
  // the point is accepted: the corrector has reached the accuracy the double residual allows, which near
  // a real task (degree-8 terms, condition 1e5..1e7) lies above newton_tolerance, where the step would
  // otherwise shrink to nothing. 0: off.
  double accept_noise_below = 0;
  // A path whose corrector has been rejected this many times with residuals in double-double stops in
  // double (step_too_small), for the double-double pass to go on from there: the double Jacobian itself
  // is then too noisy for the chord iteration to contract (condition 1e7..1e10 near a real task), and in
  // double the path would crawl on at steps of 1e-9 until its step budget ran out. 0: off.
  int max_noisy_rejections = 0;
  // A path whose |x|_inf exceeds this after any accepted step is at infinity at once (the endgame's
  // valuation test is not waited for). Infinite: off.
  double stop_norm = std::numeric_limits<double>::infinity();
  // The valuation test while tracking, before the endgame: once |x|_inf exceeds divergence_test_norm,
  // the path is sampled each time |t - t_end| has shrunk by divergence_test_ratio, and it is at infinity
  // when a coordinate grows like a stable negative power of |t - t_end| (the endgame's criteria:
  // valuation_infinity, valuation_stability) at divergence_test_samples samples in a row. A path with a
  // finite limit cannot: its valuations tend to 0 as t -> t_end. Paths to infinity near a special target
  // (a real synthesis task) need thousands of ever smaller steps in affine coordinates; this stops them
  // a decade or two after they start to diverge. Infinite: off.
  double divergence_test_norm = std::numeric_limits<double>::infinity();
  double divergence_test_ratio = 0.3;
  int divergence_test_samples = 3;
  // A path whose |x|_inf has passed large_norm gets at most large_norm_steps more steps (accepted and
  // rejected), then stops as too_many_steps at its last point. Near a real synthesis task, diverging
  // paths slow down to thousands of steps a decade beyond |x| ~ 1e2..1e3 (close approaches of other
  // paths, round-off of the degree-8 terms). Infinite norm: off.
  double large_norm = std::numeric_limits<double>::infinity();
  int large_norm_steps = 1000;
  // The stall test, beyond large_norm and before the endgame: every quarter of stall_window steps (accepted
  // and rejected; at least every step) the path is compared with its sample four quarters before. It is at
  // infinity when |x|_inf grew while |t - t_end| shrank by less than the factor stall_ratio, and the
  // largest coordinate's valuation is below stall_valuation and agrees within stall_tolerance both with
  // its growth between the two samples (log |x| / log |t - t_end|) and with the largest coordinate's
  // valuation at the older sample: a stable negative power of |t - t_end| that the path approaches too
  // slowly for the valuation test's samples. Near a real synthesis task such paths take steps of
  // 1e-4 |t - t_end| for thousands of steps; paths to finite endpoints that pass |x| = large_norm do not
  // stall so on a power law (docs/benchmarks.md). 0: off.
  double stall_ratio = 0;
  int stall_window = 300;
  double stall_valuation = -0.5;
  double stall_tolerance = 0.1;
  // Endgame.
  double endgame_start = 0.1;      // relative distance |t - t_end| / |t_start - t_end| where it begins
  double endgame_ratio = 0.1;      // checkpoints at endgame_start * ratio^k
  double endgame_min_radius = 1e-13;  // relative; the endgame gives up below it
  double valuation_infinity = -0.05;  // a stable valuation below this means the path diverges
  double valuation_stability = 0.02;  // two successive estimates within this are stable
  // Relative; below it the endgame declares divergence or circles t_end. Finite paths can look divergent
  // down to 1e-5 (cyclic-7 from its total-degree start: a branch point close to t = 0), hence so small.
  double endgame_decision_radius = 1e-8;
  double singular_residual = 1e-6;  // a Cauchy estimate is finite only if max|H| is below this * max(1,|x|)
  double max_norm = 1e10;          // |x|_inf beyond this is at infinity
  int max_cycle_number = 12;       // Cauchy endgame loops at most this many times
  int cauchy_samples = 8;          // samples per loop around t_end
  double cauchy_agreement = 1e-7;  // two Cauchy estimates agreeing this well (weighted) end the endgame
  int finish_max_steps = 80;       // budget of an attempt to track straight to t_end from a checkpoint
  int max_finish_attempts = 3;     // per path; later checkpoints leave a slow endpoint to the Cauchy endgame
  // Classification and refinement.
  double max_condition = 1e14;     // endpoints with a larger condition number are singular
  double verify_condition = 1e6;   // above it, nonsingularity is checked by Newton in double-double
  // The endgame accepts a path tracked straight to t_end whose endpoint's condition number is at most
  // this; a worse one may be singular and goes on to the Cauchy endgame. At a generic target, where
  // every endpoint is nonsingular, raise it (monodromy: ill-conditioned endpoints are real solutions,
  // and circling them mixes nearby paths).
  double finish_condition = 1e6;
  double refine_tolerance = 1e-13; // weighted Newton update that counts as converged
  // In double-double the refinement converges to 1e-3 refine_tolerance, or to its noise floor: two
  // successive updates below this that stop contracting. A nonsingular endpoint of condition 1e11..1e12 at
  // |x| ~ 2e2 (degree-8 terms of 1e18) has double-double residuals of 1e-14, and its updates stall at
  // 1e-16..4e-16 however many are taken; whether the first update happened to fall below 1e-16 decided
  // if the endpoint was kept (a physical orbit of planted case 0 came and went with the last bits of the
  // LU; docs/benchmarks.md, "Ninth session"). A singular endpoint still cannot pass: Newton converges
  // linearly there, from the double accuracy of its endgame (1e-8 at a double root), and a point within
  // 1e-14 of a singular root has a condition number above max_condition. 0: off.
  double refine_noise_below = 1e-14;
  // A path that ends singular is tracked once more from its start with the endgame deciding at this
  // relative radius, giving up at deep_min_radius, steps down to deep_min_step, without the double-double
  // pass; its new endpoint is kept if that is nonsingular. For roots the homotopy approaches only very close to t_end: in the
  // projective total-degree homotopy, cassou's roots with |x| ~ 1e4 are reached below |t| = 1e-15, and
  // at 1e-8 the Cauchy endgame circles a cluster of them (cycle 4). 0: off.
  double deep_decision_radius = 0;
  double deep_min_radius = 1e-34;
  double deep_min_step = 1e-40;
  bool deep_at_infinity = false;  // paths at infinity too (each followed to deep_decision_radius: costly)
  bool double_double_pass = true;  // retrack failed paths in double-double
  // The double-double pass starts where the double pass stopped (its last accepted point), not at t_start:
  // on the task-space first stretch, whose double failures (2% of paths, step too small) come anywhere
  // along the arc, that halved the double-double steps (docs/benchmarks.md, "Sixth session").
  bool double_double_resume = false;
};

class Tracker {
 public:
  // The homotopy must outlive the tracker. One Tracker per thread; it is reused for many paths and owns
  // all its workspace, so tracking allocates only the PathResult.
  explicit Tracker(const Homotopy& h, TrackerOptions options = {});
  // With `solver` for the double Jacobians instead of h.make_linear_solver() (a LaneGroup's lane).
  Tracker(const Homotopy& h, TrackerOptions options, std::unique_ptr<LinearSolver> solver);
  ~Tracker();
  Tracker(const Tracker&) = delete;
  Tracker& operator=(const Tracker&) = delete;

  // Tracks from (x_start, t_start) to t_end with endgame and refinement. The result does not depend on
  // which paths this tracker tracked before.
  PathResult track(const Complex* x_start, Complex t_start = 1.0, Complex t_end = 0.0);

  // Newton refinement of x at t, in double then (if needed) double-double; fills x, residual, condition
  // and code (success when it converged quadratically to a point with condition below max_condition,
  // singular otherwise).
  PathResult refine(const Complex* x, Complex t);

  // track() from (x, t_start) on, as the continuation of a path tracked elsewhere in double
  // (homotopy/lockstep_tracker.h): its next step `step` (in |t|) and whether its residuals were already in
  // double-double (TrackerOptions::residual_refinement_below) carry over; the step counts start afresh.
  PathResult resume(const Complex* x, Complex t_start, Complex t_end, double step, bool noisy);

  // What track() does once its tracking in double has failed with `code` at (x, t), after `steps`
  // accepted and `rejected` rejected steps: the double-double pass (from (x, t) with double_double_resume,
  // else from the start) where double_double_pass is set, then the endpoint's classification. For a
  // tracking in double done elsewhere (homotopy/lockstep_tracker.h).
  PathResult after_failure(const Complex* x, Complex t, PathCode code, int steps, int rejected,
                           const Complex* x_start, Complex t_start, Complex t_end);

  const TrackerOptions& options() const { return options_; }

 private:
  template <class S>
  struct Core;
  // track()'s conclusion from the double pass's outcome (tracker.cc's Outcome, as an int).
  PathResult conclude(int outcome, PathCode code, const Complex* x, Complex t_reached, int steps, int rejected,
                      int cycle, const Complex* x_start, Complex t_start, Complex t_end);
  const Homotopy& homotopy_;
  TrackerOptions options_;
  std::unique_ptr<Core<Complex>> core_;
  std::unique_ptr<Core<ComplexDD>> core_dd_;
};

}  // namespace sixbar::homotopy
