#pragma once
// analysis.json of `sixbar analyze` (docs/mechanism.md): the linkage, its crank turn (branches, circuits,
// turning points), the defects and structural errors at the task positions where it had tasks, the
// transmission angles, the link length ratio and the footprint.
#include <filesystem>

#include "io/json_file.h"
#include "io/linkage_file.h"
#include "mechanism/function_analysis.h"
#include "mechanism/task_positions.h"

namespace sixbar::io {

// `tasks`: the task positions that `analysis` was made with, or null for none.
Json analysis_to_json(const LinkageJoints& linkage, const mechanism::FunctionAnalysis& analysis,
                      const mechanism::TaskPositions* tasks);
// Throws InputError when the file cannot be written.
void write_analysis_file(const std::filesystem::path& path, const LinkageJoints& linkage,
                         const mechanism::FunctionAnalysis& analysis, const mechanism::TaskPositions* tasks);

}  // namespace sixbar::io
