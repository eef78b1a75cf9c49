#pragma once
// summary.json of `sixbar synthesize` (docs/generic-set.md): the path counts and seconds of one synthesis,
// the MPI ranks it ran on and the generic set it started from. `sixbar candidates` reads back its seconds.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "synthesis/generic_set_status.h"
#include "synthesis/synthesize.h"

namespace sixbar::io {

struct SynthesisSummaryFile {
  synthesis::SynthesisSummary summary;
  int mpi_ranks = 1;
  std::size_t tracked_on_other_ranks = 0;
  // The generic set it started from.
  std::filesystem::path generic_file;
  std::size_t generic_orbits = 0;
  synthesis::GenericSetStatus generic_status = synthesis::GenericSetStatus::kSaturated;
  bool task_space = false;
};

// Throws InputError when the file cannot be written.
void write_synthesis_summary(const std::filesystem::path& path, const SynthesisSummaryFile& file);

// The synthesis's wall-clock seconds, or nothing when the file has no field `seconds`. Throws InputError
// naming the file for malformed JSON or a `seconds` that is not a number.
std::optional<double> read_synthesis_seconds(const std::filesystem::path& path);

}  // namespace sixbar::io
