#pragma once
// The progress line of a monodromy run (`sixbar generic`, and `sixbar design` when it computes the set):
// orbits, the capture-recapture estimate, paths a second and the ETA, redrawn in place on stderr.
#include "homotopy/monodromy.h"

namespace sixbar::app {

void print_progress(const homotopy::MonodromyProgress& progress);

}  // namespace sixbar::app
