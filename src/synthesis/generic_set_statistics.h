#pragma once
// What the runs that made a generic solution set did, as the header of its file records them
// (docs/solution-set-format.md): the monodromy that computed a complete set, the synthesis that derived a
// task-space set from one, and the monodromy that closed a task-space set.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "synthesis/generic_set_status.h"

namespace sixbar::synthesis {

// compute_generic_set.
struct MonodromyRunStatistics {
  std::size_t paths_tracked = 0, paths_failed = 0;
  double seconds = 0, paths_per_second = 0;
  std::vector<std::size_t> orbits_per_node;
  int verification_loops = 0;
  std::size_t estimate_probes = 0;  // probe endpoints the capture-recapture estimate rests on
  int threads = 0, remote_slots = 0;
  std::uint64_t seed = 0;
};

// derive_task_space_set: the complete set it started from, and the synthesis's path counts.
struct DerivationStatistics {
  std::size_t from_orbits = 0;
  std::optional<GenericSetStatus> from_status;
  std::size_t paths = 0, finite_nonsingular = 0, at_infinity = 0, singular = 0, failed = 0;
  std::size_t duplicate_paths = 0, double_double = 0;
  double seconds = 0;
  std::uint64_t seed = 0;
};

// close_task_space_set.
struct ClosingStatistics {
  std::size_t orbits_before = 0, orbits_after = 0, paths_tracked = 0, paths_failed = 0;
  int verification_loops = 0;
  double seconds = 0;
};

// Each run that took part; none for a set made otherwise.
struct GenericSetStatistics {
  std::optional<MonodromyRunStatistics> monodromy;
  std::optional<DerivationStatistics> derivation;
  std::optional<ClosingStatistics> closing;
};

// The header's object: the monodromy's and the derivation's fields at the top, the derivation's origin
// under "derived_from" and the closing under "closed".
nlohmann::json to_json(const GenericSetStatistics& statistics);
// The runs an object records, read as leniently as the file has always been: a field that is missing or
// not a number of its kind keeps its default, and a run is recognized by its key field.
GenericSetStatistics statistics_from_json(const nlohmann::json& object);

}  // namespace sixbar::synthesis
