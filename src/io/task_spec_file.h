#pragma once
// TASKS.json with its target (docs/candidates.md): the 11 task positions that `synthesize` and `analyze`
// read ({"phi", "psi"}), plus the joint, the crank angle and joint angle they start from, and the target
// function itself in the schema of one joint of functions.json:
//   {"phi": [11], "psi": [11], "joint": "B", "phi_start": x, "psi_start": y,
//    "target": {"order", "constant", "cos", "sin"}}
#include <filesystem>
#include <string>

#include "candidates/task_selection.h"
#include "io/json_file.h"

namespace sixbar::io {

Json task_spec_to_json(const candidates::TaskSpec& spec);
void save_task_spec_file(const std::filesystem::path& path, const candidates::TaskSpec& spec);

// Refuses a file without a target (the structural error needs it), an unknown joint, psi_start that is not
// f(phi_start), and everything load_tasks_file refuses; errors name the file and the key.
candidates::TaskSpec parse_task_spec(const Json& json, const std::string& where);
candidates::TaskSpec load_task_spec_file(const std::filesystem::path& path);

// "A".."D" to a joint; throws InputError naming `where` otherwise.
trajectory::Joint parse_joint(const std::string& letter, const std::string& where);

}  // namespace sixbar::io
