#include "support/planted_preimage.h"

#include <algorithm>
#include <limits>

#include "homotopy/double_double.h"
#include "homotopy/parameter_homotopy.h"
#include "homotopy/solve.h"
#include "homotopy/tracker.h"
#include "mechanism/newton.h"
#include "synthesis/synthesize.h"
#include "synthesis/route.h"
#include "synthesis/tracking_space.h"

namespace sixbar::synthesis {
namespace {

// The root of the task as written near the planted unknowns x, by Newton in double-double on the system at
// the task's parameters p: for a linkage planted in double it can be 1e-4 to 1e-2 away at condition 1e13
// to 1e15, beyond the few iterations of Tracker::refine (the hard-conditioned cases 8 and 37 of
// bench/synthesis/cases/hard-conditioned-40.jsonl: 1.8e-4 and 6.3e-5). x itself where Newton fails.
std::vector<Complex> root_near(const homotopy::System& system, const std::vector<Complex>& p,
                               const mechanism::Unknowns& x) {
  std::vector<homotopy::ComplexDD> v(x.begin(), x.end()), p_dd(p.begin(), p.end());
  mechanism::NewtonOptions options;
  options.max_iterations = 30;
  options.step_tolerance = 1e-28;
  if (mechanism::newton_refine(system, p_dd.data(), v.data(), options).code != mechanism::NewtonCode::converged)
    return {x.begin(), x.end()};
  std::vector<Complex> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = homotopy::to_double(v[i]);
  return out;
}

}  // namespace

mechanism::Linkage PlantedPreimage::linkage() const {
  mechanism::Unknowns u{};
  std::copy_n(at_task.x.begin(), std::min<std::size_t>(at_task.x.size(), u.size()), u.begin());
  return mechanism::linkage_from_unknowns(u);
}

PlantedPreimage planted_preimage(const mechanism::Parameters& task, const mechanism::Linkage& planted,
                                 const GenericSet& generic, std::uint64_t seed, bool track_preimage) {
  const TrackingSpace space(generic);
  // From the task (t = 1) to the set's parameters (t = 0): synthesize's route (synthesis/route.h) run
  // backwards, each leg with the inverse gamma (gamma and 1 / gamma trace one arc).
  const Route route = synthesis_route(generic, task, homotopy::gamma_from_seed(seed), SynthesisOptions().final_stretch);
  std::vector<homotopy::ParameterHomotopy> back;
  for (const Leg* leg : {&route.final_stretch, &route.first_stretch})
    back.emplace_back(space.system(), leg->to, leg->from, 1.0 / leg->gamma);
  homotopy::Tracker refine(back.front(), kPreimageTracker);
  const mechanism::Unknowns x = planted.unknowns();
  PlantedPreimage out;
  out.at_task = refine.refine(root_near(space.system(), route.final_stretch.to, x).data(), 1.0);
  if (!track_preimage) return out;
  std::vector<Complex> at = out.at_task.x;
  for (const auto& leg : back) {
    homotopy::Tracker tracker(leg, kPreimageTracker);
    out.preimage = tracker.track(at.data());
    if (!homotopy::is_success(out.preimage.code)) {
      // Once more with the jump tracker's step control (steps aimed 100 times tighter), the preimage
      // tracker's lack of tests for infinity, and no step budget beyond |x| = 100: a planted path
      // (condition 4e11 at its task) that stopped at the start took 115,000 such steps (about 3 s).
      homotopy::TrackerOptions tight = kJumpTracker;
      tight.divergence.stop_norm = kPreimageTracker.divergence.stop_norm;
      tight.divergence.stall_ratio = kPreimageTracker.divergence.stall_ratio;
      tight.divergence.large_norm = std::numeric_limits<double>::infinity();
      tight.step.max_steps = 200000;
      homotopy::Tracker retry(leg, tight);
      out.preimage = retry.track(at.data());
    }
    if (!homotopy::is_success(out.preimage.code)) break;
    at = out.preimage.x;
  }
  return out;
}

}  // namespace sixbar::synthesis
