#include "synthesis/planted_preimage.h"

#include <algorithm>
#include <limits>

#include "homotopy/parameter_homotopy.h"
#include "homotopy/solve.h"
#include "homotopy/tracker.h"
#include "synthesis/synthesize.h"

namespace sixbar::synthesis {

mechanism::Linkage PlantedPreimage::linkage() const {
  mechanism::Unknowns u{};
  std::copy_n(at_task.x.begin(), std::min<std::size_t>(at_task.x.size(), u.size()), u.begin());
  return mechanism::linkage_from_unknowns(u);
}

PlantedPreimage planted_preimage(const mechanism::Parameters& task, const mechanism::Linkage& planted,
                                 const GenericSet& generic, std::uint64_t seed, bool track_preimage) {
  const mechanism::SynthesisSystem system;
  // Task (t = 1) to generic parameters (t = 0): the arc of synthesize's gamma, run backwards.
  const homotopy::ParameterHomotopy to_generic(system, std::vector<Complex>(task.begin(), task.end()),
                                               generic.parameters, 1.0 / homotopy::gamma_from_seed(seed));
  homotopy::Tracker tracker(to_generic, SynthesisOptions::preimage_tracker_options());
  const mechanism::Unknowns x = planted.unknowns();
  PlantedPreimage out;
  out.at_task = tracker.refine(x.data(), 1.0);
  if (!track_preimage) return out;
  out.preimage = tracker.track(out.at_task.x.data());
  if (!homotopy::is_success(out.preimage.code)) {
    // Once more with the jump tracker's step control (steps aimed 100 times tighter), the preimage
    // tracker's lack of tests for infinity, and no step budget beyond |x| = 100: a planted path (condition
    // 4e11 at its task) that stopped at the start took 115,000 such steps (about 3 s).
    const homotopy::TrackerOptions preimage = SynthesisOptions::preimage_tracker_options();
    homotopy::TrackerOptions tight = SynthesisOptions::jump_tracker_options();
    tight.stop_norm = preimage.stop_norm;
    tight.stall_ratio = preimage.stall_ratio;
    tight.large_norm = std::numeric_limits<double>::infinity();
    tight.max_steps = 200000;
    homotopy::Tracker retry(to_generic, tight);
    out.preimage = retry.track(out.at_task.x.data());
  }
  return out;
}

}  // namespace sixbar::synthesis
