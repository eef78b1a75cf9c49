#include "homotopy/lockstep_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "homotopy/step_rule.h"

namespace sixbar::homotopy {
namespace {

using Lanes = ComplexLanes<LockstepTracker::kLanes>;
using Vector = Lanes::Vector;
typedef long long Mask __attribute__((vector_size(32)));  // a lane selection: 0 or -1
static_assert(LockstepTracker::kLanes == 4, "the masks below are written for four lanes");

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool has(unsigned lanes, int lane) { return (lanes >> lane) & 1u; }
Mask mask_of(unsigned lanes) {
  return Mask{-static_cast<long long>(lanes & 1u), -static_cast<long long>((lanes >> 1) & 1u),
              -static_cast<long long>((lanes >> 2) & 1u), -static_cast<long long>((lanes >> 3) & 1u)};
}
// a where m, else b.
Lanes select(Mask m, const Lanes& a, const Lanes& b) { return {m ? a.re : b.re, m ? a.im : b.im}; }
// x + s v for a real s per lane.
Lanes axpy(const Lanes& x, Vector s, const Lanes& v) { return {x.re + s * v.re, x.im + s * v.im}; }
Lanes real_lanes(Vector t) { return {t, Vector{}}; }

}  // namespace

LockstepTracker::LockstepTracker(const Homotopy& h, const TrackerOptions& options)
    : h_(h), o_(options), handoff_norm_(std::min({options.divergence.stop_norm, options.divergence.large_norm, options.divergence.test_norm})),
      n_(h.num_variables()), lu_(n_) {
  for (auto* v : {&x_, &xp_, &k1_, &k2_, &k3_, &k4_, &dx_, &h_val_, &ht_, &ht_corrector_}) v->resize(n_);
  w2_.assign(n_, Vector{} + 1.0);
  x_dd_.resize(n_);
  h_dd_.resize(n_);
  o_.validate();
}

void LockstepTracker::residual_in_double_double(int lane, Complex t) {
  for (int i = 0; i < n_; ++i) x_dd_[i] = ComplexDD(xp_[i].lane(lane));
  h_.evaluate(x_dd_.data(), ComplexDD(t), h_dd_.data(), nullptr, nullptr);
  for (int i = 0; i < n_; ++i) h_val_[i].set_lane(lane, to_double(h_dd_[i]));
}

Vector LockstepTracker::wnorm(const Lanes* v) const {
  Vector m{};
  for (int k = 0; k < n_; ++k) {
    const Vector a = (v[k].re * v[k].re + v[k].im * v[k].im) / w2_[k];
    m = a > m ? a : m;
  }
  Vector out;
  for (int l = 0; l < kLanes; ++l) out[l] = std::isfinite(m[l]) ? std::sqrt(m[l]) : kInfinity;
  return out;
}

unsigned LockstepTracker::velocity(const Lanes* p, const Lanes& t, Lanes* out, unsigned lanes) {
  h_.evaluate_lanes(p, t, h_val_.data(), lu_.matrix(), ht_.data());
  unsigned ok = lu_.factor(lanes);
  for (int i = 0; i < n_; ++i) out[i] = -ht_[i];
  lu_.solve(out);
  for (int l = 0; l < kLanes; ++l)
    for (int i = 0; i < n_ && has(ok, l); ++i)
      if (!std::isfinite(out[i].re[l]) || !std::isfinite(out[i].im[l])) ok &= ~(1u << l);
  return ok;
}

// Tracker's correct(), lane by lane: the first update's size steers the step and guards against jumps;
// later updates must contract by 4, or stall below accept_noise_below (the noise floor), or, once below
// residual_refinement_below, go on with residuals in double-double (`refined` for this correction, and the
// lane noisy from then on).
unsigned LockstepTracker::correct(const Lanes& t, unsigned lanes, Vector& first) {
  h_.evaluate_lanes(xp_.data(), t, h_val_.data(), lu_.matrix(), ht_corrector_.data());
  unsigned iterating = lu_.factor(lanes), converged = 0, refined = 0;
  const bool can_refine = o_.corrector.residual_refinement_below > 0;
  Vector previous{};
  for (int j = 0; j < o_.corrector.max_iterations && iterating; ++j) {
    const unsigned exact = iterating & (noisy_ | refined);  // residuals in double-double
    if (j > 0 && (iterating & ~exact)) h_.evaluate_lanes(xp_.data(), t, h_val_.data(), nullptr, nullptr);
    for (int l = 0; l < kLanes; ++l)
      if (has(exact, l)) residual_in_double_double(l, t.lane(l));
    for (int i = 0; i < n_; ++i) dx_[i] = -h_val_[i];
    lu_.solve(dx_.data());
    const Vector e = wnorm(dx_.data());
    const Mask update = mask_of(iterating);
    for (int i = 0; i < n_; ++i) xp_[i] = select(update, xp_[i] + dx_[i], xp_[i]);
    for (int l = 0; l < kLanes; ++l) {
      if (!has(iterating, l)) continue;
      const unsigned bit = 1u << l;
      if (!(e[l] < kInfinity)) {
        iterating &= ~bit;
        continue;
      }
      if (j == 0) {
        first[l] = e[l];
        if (e[l] > o_.step.max_first_correction) {  // too far from the path: a jump is likely
          iterating &= ~bit;
          continue;
        }
      } else if (e[l] > 0.25 * previous[l]) {
        if (std::max(e[l], previous[l]) < o_.corrector.accept_noise_below) {  // at the noise floor
          converged |= bit;
          iterating &= ~bit;
        } else if (can_refine && !((refined | noisy_) & bit) && e[l] < o_.corrector.residual_refinement_below) {
          refined |= bit;  // round-off: one more try with exact residuals
          noisy_ |= bit;
          previous[l] = kInfinity;
        } else {
          iterating &= ~bit;
        }
        continue;
      }
      if (e[l] < o_.corrector.tolerance) {
        converged |= bit;
        iterating &= ~bit;
        continue;
      }
      previous[l] = e[l];
    }
  }
  return converged;
}

void LockstepTracker::run(const Callbacks& cb) {
  Run r;
  r.xl.resize(n_);
  for (;;) {
    bool waiting = false;
    const bool fed = admit(cb, r, waiting);
    if (!r.active) {
      if (!waiting && !fed) return;
      if (waiting) cb.wait();
      continue;
    }
    if (const unsigned need = r.active & ~r.have_k1) {
      first_stages(cb, r, need);
      if (!r.active) continue;
    }
    for (int l = 0; l < kLanes; ++l)
      if (has(r.active, l) && r.steps[l] + r.rejected[l] >= o_.step.max_steps)
        end_lane(cb, r, l, Ending::failed, PathCode::too_many_steps);
    if (!r.active) continue;
    Step step;
    const unsigned accepted = advance(r, step);
    settle(cb, r, step, accepted);
  }
}

// Fills the empty lanes from cb.feed; true when a path came, `waiting` when feed said wait.
bool LockstepTracker::admit(const Callbacks& cb, Run& r, bool& waiting) {
  const int n = n_;
  bool fed = false;
  for (int l = 0; l < kLanes; ++l) {
    if (has(r.active, l)) continue;
    const Feed f = cb.feed(l, r.xl.data());
    if (f == Feed::wait) waiting = true;
    if (f != Feed::path) continue;
    fed = true;
    for (int i = 0; i < n; ++i) {
      x_[i].set_lane(l, r.xl[i]);
      w2_[i][l] = std::max(1.0, std::norm(r.xl[i]));
    }
    r.active |= 1u << l;
    r.have_k1 &= ~(1u << l);
    r.s[l] = 0;
    r.step[l] = o_.step.initial_step;
    r.steps[l] = r.rejected[l] = r.noisy_rejected[l] = 0;
    noisy_ &= ~(1u << l);
  }
  return fed;
}

// The first stage at a path's start for the lanes in `need` (later ones come from the corrector's
// factorization); a lane whose start cannot be factored fails.
void LockstepTracker::first_stages(const Callbacks& cb, Run& r, unsigned need) {
  const int n = n_;
  Vector t0;
  for (int l = 0; l < kLanes; ++l) t0[l] = 1.0 - r.s[l];
  Lanes* k1 = k2_.data();  // scratch
  const unsigned ok = velocity(x_.data(), real_lanes(t0), k1, need);
  const Mask m = mask_of(ok & need);
  for (int i = 0; i < n; ++i) k1_[i] = select(m, k1[i], k1_[i]);
  r.have_k1 |= ok & need;
  for (int l = 0; l < kLanes; ++l)
    if (has(need & ~ok, l)) end_lane(cb, r, l, Ending::failed, PathCode::newton_failed);
}

// One step of every active lane: the step rule's proposal, classical RK4 on dx/dt = -(dH/dx)^{-1} dH/dt
// and the corrector, all lanes at once; the accepted lanes move to their new points. Returns them.
unsigned LockstepTracker::advance(Run& r, Step& p) {
  const int n = n_;
  const double cap = o_.step.max_step;  // the segment t = 1 -> 0 has length 1
  Vector t, dt, t_new;
  for (int l = 0; l < kLanes; ++l) {
    const step_rule::Proposal proposal = step_rule::propose(r.s[l], r.step[l], cap, 1.0);
    p.hs[l] = proposal.fraction;
    p.last[l] = proposal.last;
    t[l] = 1.0 - r.s[l];
    dt[l] = -p.hs[l];
    t_new[l] = p.last[l] ? 0.0 : t[l] + dt[l];
  }
  const Vector half = dt * 0.5, sixth = dt / 6.0;
  unsigned ok = r.active;
  for (int i = 0; i < n; ++i) xp_[i] = axpy(x_[i], half, k1_[i]);
  ok &= velocity(xp_.data(), real_lanes(t + half), k2_.data(), ok);
  for (int i = 0; i < n; ++i) xp_[i] = axpy(x_[i], half, k2_[i]);
  ok &= velocity(xp_.data(), real_lanes(t + half), k3_.data(), ok);
  for (int i = 0; i < n; ++i) xp_[i] = axpy(x_[i], dt, k3_[i]);
  ok &= velocity(xp_.data(), real_lanes(t_new), k4_.data(), ok);
  const Lanes two(2.0);
  for (int i = 0; i < n; ++i) xp_[i] = axpy(x_[i], sixth, k1_[i] + two * (k2_[i] + k3_[i]) + k4_[i]);
  p.first = Vector{};
  const unsigned accepted = ok ? correct(real_lanes(t_new), ok, p.first) : 0;
  if (accepted) {
    // The next first stage from the corrector's factorization at the predicted point (Tracker's reuse).
    for (int i = 0; i < n; ++i) k2_[i] = -ht_corrector_[i];
    lu_.solve(k2_.data());
    const Mask m = mask_of(accepted);
    for (int i = 0; i < n; ++i) {
      x_[i] = select(m, xp_[i], x_[i]);
      k1_[i] = select(m, k2_[i], k1_[i]);
    }
  }
  return accepted;
}

// Each active lane after the step: an accepted one moves on, arrives at t = 0 or is handed back past
// handoff_norm_; a rejected one halves its step or fails as Tracker's path would.
void LockstepTracker::settle(const Callbacks& cb, Run& r, const Step& p, unsigned accepted) {
  const int n = n_;
  for (int l = 0; l < kLanes; ++l) {
    if (!has(r.active, l)) continue;
    if (has(accepted, l)) {
      ++r.steps[l];
      r.s[l] = p.last[l] ? 1.0 : r.s[l] + p.hs[l];
      for (int i = 0; i < n; ++i) w2_[i][l] = std::max(1.0, x_[i].re[l] * x_[i].re[l] + x_[i].im[l] * x_[i].im[l]);
      if (p.last[l]) {
        end_lane(cb, r, l, Ending::arrived);
        continue;
      }
      r.step[l] = step_rule::after_acceptance(p.hs[l], p.first[l], o_.step);
      double norm = 0;
      for (int i = 0; i < n; ++i) norm = std::max(norm, w2_[i][l]);
      if (std::sqrt(norm) > handoff_norm_) end_lane(cb, r, l, Ending::handed_back);
    } else {
      ++r.rejected[l];
      if (step_rule::too_many_noisy_rejections(has(noisy_, l), r.noisy_rejected[l], o_.corrector)) {
        end_lane(cb, r, l, Ending::failed, PathCode::step_too_small);  // at the last accepted point
        continue;
      }
      r.step[l] = step_rule::after_rejection(p.hs[l]);
      if (step_rule::too_small(r.step[l], 1.0, o_.step)) end_lane(cb, r, l, Ending::failed, PathCode::step_too_small);
    }
  }
}

// Empties `lane`, reporting where its path stopped to cb.done.
void LockstepTracker::end_lane(const Callbacks& cb, Run& r, int lane, Ending ending, PathCode code) {
  r.active &= ~(1u << lane);
  for (int i = 0; i < n_; ++i) r.xl[i] = x_[i].lane(lane);
  const Stop stop{ending, ending == Ending::arrived ? 0.0 : 1.0 - r.s[lane], code, r.steps[lane],
                  r.rejected[lane], r.step[lane], has(noisy_, lane)};
  cb.done(lane, r.xl.data(), stop);
}

PathResult conclude_lockstep_path(Tracker& tracker, const Complex* x, const LockstepTracker::Stop& stop,
                                  const Complex* x_start) {
  using Ending = LockstepTracker::Ending;
  if (stop.ending == Ending::failed)
    return tracker.after_failure(x, stop.t, stop.code, stop.steps, stop.rejected, x_start, 1.0, 0.0);
  PathResult r = stop.ending == Ending::handed_back ? tracker.resume(x, stop.t, 0.0, stop.step, stop.noisy)
                                                     : tracker.refine(x, 0.0);
  if (stop.ending == Ending::arrived && !is_success(r.code)) r = tracker.track(x_start, 1.0, 0.0);
  r.steps += stop.steps;
  r.rejected_steps += stop.rejected;
  return r;
}

}  // namespace sixbar::homotopy
