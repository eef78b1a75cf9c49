#pragma once
// The checkpoint of a monodromy run (docs/generic-set.md): a set file (homotopy/set_file.h) with the main
// graph's parameter points, gammas, known solutions and the done flags of every (solution, edge), so that
// a resumed run redoes what was in flight and loses nothing.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "homotopy/monodromy_graph.h"
#include "homotopy/system.h"

namespace sixbar::homotopy {

struct MonodromyCheckpointCounts {
  std::size_t paths_tracked = 0, paths_failed = 0;
  double seconds = 0;
};

void save_monodromy_checkpoint(const std::filesystem::path& file, const System& system, int group_order,
                               std::uint64_t seed, const MonodromyGraph& graph, const MonodromyCheckpointCounts& counts);

// Reads the main graph into `graph` (made for the system's unknowns and the run's duplicate tolerance).
// Throws io::InputError, naming the file, for a checkpoint of another system or group, of other base
// parameters (when `base` is not empty), or malformed.
MonodromyCheckpointCounts load_monodromy_checkpoint(const std::filesystem::path& file, const System& system,
                                                    int group_order, const std::vector<Complex>& base,
                                                    MonodromyGraph& graph);

}  // namespace sixbar::homotopy
