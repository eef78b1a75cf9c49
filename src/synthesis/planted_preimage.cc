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
  homotopy::TrackerOptions careful = SynthesisOptions::careful_tracker_options();
  careful.double_double_pass = true;
  careful.max_steps = 20000;
  careful.stop_norm = std::numeric_limits<double>::infinity();  // a generic target has no endpoint at infinity
  homotopy::Tracker tracker(to_generic, careful);
  const mechanism::Unknowns x = planted.unknowns();
  PlantedPreimage out;
  out.at_task = tracker.refine(x.data(), 1.0);
  if (track_preimage) out.preimage = tracker.track(out.at_task.x.data());
  return out;
}

}  // namespace sixbar::synthesis
