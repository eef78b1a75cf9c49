#include "io/synthesis_summary_file.h"

#include "io/json_file.h"

namespace sixbar::io {

void write_synthesis_summary(const std::filesystem::path& path, const SynthesisSummaryFile& file) {
  const synthesis::SynthesisSummary& s = file.summary;
  const Json summary = {{"paths", s.paths},
                        {"finite_nonsingular", s.finite_nonsingular},
                        {"physical", s.physical},
                        {"at_infinity", s.at_infinity},
                        {"singular", s.singular},
                        {"failed", s.failed},
                        {"double_double", s.double_double},
                        {"duplicate_paths", s.duplicate_paths},
                        {"jump_retracked", s.jump_retracked},
                        {"twins_found", s.twins_found},
                        {"jump_members_tracked", s.jump_members_tracked},
                        {"jumps_found_through_members", s.jumps_found_through_members},
                        {"cognate_rescued", s.cognate_rescued},
                        {"lost_retracked", s.lost_retracked},
                        {"lost_rescued", s.lost_rescued},
                        {"first_retracked", s.first_retracked},
                        {"first_colliding", s.first_colliding},
                        {"first_through_cognates", s.first_through_cognates},
                        {"seconds", s.seconds},
                        {"route_seed", s.route_seed},
                        {"route_candidate", s.route_candidate},
                        {"pilot_paths", s.pilot_paths},
                        {"seconds_pilot", s.seconds_pilot},
                        {"mpi_ranks", file.mpi_ranks},
                        {"tracked_on_other_ranks", file.tracked_on_other_ranks},
                        {"generic_set", {{"file", file.generic_file.string()},
                                         {"orbits", file.generic_orbits},
                                         {"status", synthesis::to_string(file.generic_status)},
                                         {"parameter_space", file.task_space ? "task_space" : "full"}}}};
  save_json_file(path, summary);
}

std::optional<double> read_synthesis_seconds(const std::filesystem::path& path) {
  const Json summary = load_json_file(path);
  if (!has_field(summary, "seconds")) return std::nullopt;
  return require_number(summary, "seconds", path.string());
}

}  // namespace sixbar::io
