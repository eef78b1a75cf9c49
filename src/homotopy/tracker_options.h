#pragma once
// The path tracker's settings (homotopy/tracker.h, docs/homotopy.md "Tracker options"), grouped by the part
// of the tracker that reads them, with named presets to start from: a caller copies a preset and replaces
// or edits one named part (`kDefaultTracker.with(kConservativeSteps)`), and validate() refuses settings
// that contradict each other. Trivially copyable: MPI ranks receive them as bytes (parallel/messages.h).
#include <limits>
#include <type_traits>

namespace sixbar::homotopy {

// The step control (docs/equations.md §7): each step is a fraction of the current segment; t moves on
// straight segments.
struct StepControl {
  double initial_step = 0.05;  // relative to |t_start - t_end|
  double max_step = 0.25;      // relative to the segment's length
  double min_step = 1e-14;     // relative to |t_start - t_end|
  int max_steps = 20000;       // accepted + rejected steps per path, endgame included
  double predictor_target = 1e-4;      // the first Newton update the step control aims for
  double max_first_correction = 1e-2;  // larger first Newton updates are rejected (path-jumping guard)
};

// The corrector: a chord (simplified Newton) iteration in the weighted norm max_i |dx_i| / max(1, |x_i|).
struct CorrectorOptions {
  int max_iterations = 5;   // chord updates per corrector call (one factorization)
  double tolerance = 1e-9;  // weighted norm of the update that counts as converged
  // When the double corrector stalls at the level of round-off (updates below residual_refinement_below
  // that no longer contract), its residual is evaluated in double-double for the rest of that correction,
  // with the double Jacobian kept: a noise-limited point then converges as far as the conditioning allows
  // (iterative refinement), where tracking in double alone would shrink the step to nothing. Degree-8
  // terms of size |x|^8 make this the common failure of the Stephenson II paths near a real task. 0: off.
  double residual_refinement_below = 0;
  // Updates that stop contracting while both they and the one before are below this are round-off, and
  // the point is accepted: the corrector has reached the accuracy the double residual allows, which near
  // a real task (degree-8 terms, condition 1e5..1e7) lies above the tolerance, where the step would
  // otherwise shrink to nothing. 0: off.
  double accept_noise_below = 0;
  // A path whose corrector has been rejected this many times with residuals in double-double stops in
  // double (step_too_small), for the double-double pass to go on from there: the double Jacobian itself
  // is then too noisy for the chord iteration to contract (condition 1e7..1e10 near a real task), and in
  // double the path would crawl on at steps of 1e-9 until its step budget ran out. 0: off.
  int max_noisy_rejections = 0;
};

// The tests for paths to infinity while tracking, before the endgame. They judge the tracked coordinates,
// so they are for affine homotopies (homotopy::SolveOptions::projective).
struct DivergenceTests {
  // A path whose |x|_inf exceeds this after any accepted step is at infinity at once. Infinite: off.
  double stop_norm = std::numeric_limits<double>::infinity();
  // The valuation test: once |x|_inf exceeds test_norm, the path is sampled each time |t - t_end| has
  // shrunk by test_ratio, and it is at infinity when a coordinate grows like a stable negative power of
  // |t - t_end| (the endgame's valuation_infinity, valuation_stability) at test_samples samples in a row.
  // A path with a finite limit cannot: its valuations tend to 0 as t -> t_end. Paths to infinity near a
  // special target (a real synthesis task) need thousands of ever smaller steps in affine coordinates;
  // this stops them a decade or two after they start to diverge. Infinite: off.
  double test_norm = std::numeric_limits<double>::infinity();
  double test_ratio = 0.3;
  int test_samples = 3;
  // A path whose |x|_inf has passed large_norm gets at most large_norm_steps more steps (accepted and
  // rejected), then stops as too_many_steps at its last point. Near a real synthesis task, diverging
  // paths slow down to thousands of steps a decade beyond |x| ~ 1e2..1e3 (close approaches of other
  // paths, round-off of the degree-8 terms). Infinite norm: off.
  double large_norm = std::numeric_limits<double>::infinity();
  int large_norm_steps = 1000;
  // The stall test, beyond large_norm: every quarter of stall_window steps (accepted and rejected; at
  // least every step) the path is compared with its sample four quarters before. It is at infinity when
  // |x|_inf grew while |t - t_end| shrank by less than the factor stall_ratio, and the largest
  // coordinate's valuation is below stall_valuation and agrees within stall_tolerance both with its growth
  // between the two samples (log |x| / log |t - t_end|) and with its valuation at the older sample: a
  // stable negative power of |t - t_end| that the path approaches too slowly for the valuation test's
  // samples. Paths to finite endpoints that pass |x| = large_norm do not stall so on a power law
  // (docs/benchmarks.md). 0: off.
  double stall_ratio = 0;
  int stall_window = 300;
  double stall_valuation = -0.5;
  double stall_tolerance = 0.1;
};

// The endgame near t_end: checkpoints with a valuation test for paths that diverge, attempts to track
// straight in, and the Cauchy integral for singular endpoints (docs/equations.md §7).
struct EndgameOptions {
  double start = 0.1;           // relative distance |t - t_end| / |t_start - t_end| where it begins
  double ratio = 0.1;           // checkpoints at start * ratio^k
  double min_radius = 1e-13;    // relative; the endgame gives up below it
  double valuation_infinity = -0.05;  // a stable valuation below this means the path diverges
  double valuation_stability = 0.02;  // two successive estimates within this are stable
  // Relative; below it the endgame declares divergence or circles t_end. Finite paths can look divergent
  // down to 1e-5 (cyclic-7 from its total-degree start: a branch point close to t = 0), hence so small.
  double decision_radius = 1e-8;
  double singular_residual = 1e-6;  // a Cauchy estimate is finite only if max|H| is below this * max(1,|x|)
  double max_norm = 1e10;           // |x|_inf beyond this is at infinity
  int max_cycle_number = 12;        // Cauchy endgame loops at most this many times
  int cauchy_samples = 8;           // samples per loop around t_end
  double cauchy_agreement = 1e-7;   // two Cauchy estimates agreeing this well (weighted) end the endgame
  int finish_max_steps = 80;        // budget of an attempt to track straight to t_end from a checkpoint
  int max_finish_attempts = 3;      // per path; later checkpoints leave a slow endpoint to the Cauchy endgame
  // The endgame accepts a path tracked straight to t_end whose endpoint's condition number is at most
  // this; a worse one may be singular and goes on to the Cauchy endgame. At a generic target, where
  // every endpoint is nonsingular, raise it (monodromy: ill-conditioned endpoints are real solutions,
  // and circling them mixes nearby paths).
  double finish_condition = 1e6;
  // A path that ends singular is tracked once more from its start with the endgame deciding at this
  // relative radius, giving up at deep_min_radius, steps down to deep_min_step, without the double-double
  // pass; its new endpoint is kept if that is nonsingular. For roots the homotopy approaches only very
  // close to t_end: in the projective total-degree homotopy, cassou's roots with |x| ~ 1e4 are reached
  // below |t| = 1e-15, and at 1e-8 the Cauchy endgame circles a cluster of them (cycle 4). 0: off.
  double deep_decision_radius = 0;
  double deep_min_radius = 1e-34;
  double deep_min_step = 1e-40;
  bool deep_at_infinity = false;  // paths at infinity too (each followed to deep_decision_radius: costly)
};

// Precision: the double-double pass for paths that fail in double, and the endpoints' refinement and
// classification by condition number.
struct PrecisionOptions {
  bool double_double_pass = true;  // retrack failed paths in double-double
  // The double-double pass starts where the double pass stopped (its last accepted point), not at t_start:
  // on the task-space first stretch, whose double failures (2% of paths, step too small) come anywhere
  // along the arc, that halved the double-double steps (docs/benchmarks.md).
  bool double_double_resume = false;
  double max_condition = 1e14;     // endpoints with a larger condition number are singular
  double verify_condition = 1e6;   // above it, nonsingularity is checked by Newton in double-double
  double refine_tolerance = 1e-13; // weighted Newton update that counts as converged
  // In double-double the refinement converges to 1e-3 refine_tolerance, or to its noise floor: two
  // successive updates below this that stop contracting. A nonsingular endpoint of condition 1e11..1e12 at
  // |x| ~ 2e2 (degree-8 terms of 1e18) has double-double residuals of 1e-14, and its updates stall at
  // 1e-16..4e-16 however many are taken, so a fixed count decided by the last bits of the LU whether it was
  // kept (docs/benchmarks.md). A singular endpoint still cannot pass: Newton converges linearly there, from
  // the double accuracy of its endgame (1e-8 at a double root), and a point within 1e-14 of a singular
  // root has a condition number above max_condition. 0: off.
  double refine_noise_below = 1e-14;
};

struct TrackerOptions {
  StepControl step;
  CorrectorOptions corrector;
  DivergenceTests divergence;
  EndgameOptions endgame;
  PrecisionOptions precision;

  // This preset with one part replaced.
  constexpr TrackerOptions with(const StepControl& s) const { return replaced(&TrackerOptions::step, s); }
  constexpr TrackerOptions with(const CorrectorOptions& c) const { return replaced(&TrackerOptions::corrector, c); }
  constexpr TrackerOptions with(const DivergenceTests& d) const { return replaced(&TrackerOptions::divergence, d); }
  constexpr TrackerOptions with(const EndgameOptions& e) const { return replaced(&TrackerOptions::endgame, e); }
  constexpr TrackerOptions with(const PrecisionOptions& p) const { return replaced(&TrackerOptions::precision, p); }

  // Throws std::invalid_argument naming the first setting that is out of range or contradicts another.
  void validate() const;

 private:
  template <class Part>
  constexpr TrackerOptions replaced(Part TrackerOptions::*part, const Part& value) const {
    TrackerOptions o = *this;
    o.*part = value;
    return o;
  }
};

static_assert(std::is_trivially_copyable_v<TrackerOptions>, "TrackerOptions travels as bytes (parallel/messages.h)");

// Steps aimed 1000 times tighter than the defaults (predictor_target 1e-7) with twice the budget, a
// conservative setting for paths that a looser tracker let jump.
inline constexpr StepControl kConservativeSteps{
    .max_steps = 40000, .predictor_target = 1e-7, .max_first_correction = 1e-4};

// The defaults: a general-purpose tracker with an endgame, for total-degree and parameter homotopies.
inline constexpr TrackerOptions kDefaultTracker{};
// The defaults with conservative steps.
inline constexpr TrackerOptions kConservativeTracker = kDefaultTracker.with(kConservativeSteps);

}  // namespace sixbar::homotopy
