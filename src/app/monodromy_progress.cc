#include "app/monodromy_progress.h"

#include <cstdio>
#include <string>

#include "app/duration.h"

namespace sixbar::app {

void print_progress(const homotopy::MonodromyProgress& p) {
  double eta = 0;
  // Closing the set costs about one path per graph edge per orbit.
  const double remaining = p.edges * p.estimated_orbits - static_cast<double>(p.paths_tracked);
  if (remaining > 0 && p.paths_per_second > 0) eta = remaining / p.paths_per_second;
  std::fprintf(stderr, "\r[%s] orbits %zu (%zu solutions) | est. %s | %zu paths, %.0f/s, %zu failed | queue %zu%s%s   ",
               format_duration(p.seconds).c_str(), p.orbits, 6 * p.orbits,
               p.estimated_orbits <= 0 ? "-"
               : p.estimate_returns > 0
                   ? (std::to_string(static_cast<long long>(p.estimated_orbits)) + " ± " +
                      std::to_string(static_cast<long long>(p.estimate_error)))
                         .c_str()
                   : std::to_string(static_cast<long long>(p.estimated_orbits)).c_str(),
               p.paths_tracked, p.paths_per_second, p.paths_failed, p.pending,
               p.verification_loops_done > 0 ? " | verifying" : "",
               eta > 0 ? (" | ETA " + format_duration(eta)).c_str() : "");
  std::fflush(stderr);
}

}  // namespace sixbar::app
