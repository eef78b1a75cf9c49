#pragma once
// The motion file (JSON, docs/motion-file.md): a TRR chain, its wrist points, optional wingtip points,
// the discretization spacing, the inverse-kinematics branch, the Fourier orders and the wrist-angle
// samples. Reading validates the file and throws io::InputError naming the item; whether the chain reaches
// the wrist points is the first stage's to find (trajectory::fit_joint_functions), throw_if_failed's to say.
#include <filesystem>
#include <string>

#include "io/json_file.h"
#include "trajectory/joint_function_fit.h"
#include "trajectory/motion.h"

namespace sixbar::io {

// Reads and validates a motion file. Throws InputError("FILE: ITEM: what is wrong").
trajectory::Motion read_motion_file(const std::filesystem::path& path);
// The same for parsed JSON; `origin` names it in messages.
trajectory::Motion parse_motion(const Json& json, const std::string& origin);

Json motion_to_json(const trajectory::Motion& motion);
void write_motion_file(const std::filesystem::path& path, const trajectory::Motion& motion);

// Throws InputError describing why the first stage failed on a validated motion (a wrist point out of
// reach, or a discretized point P_k between two reachable ones on the y-axis, for instance). Does nothing
// when `fit` succeeded.
void throw_if_failed(const trajectory::JointFunctionFit& fit, const trajectory::Motion& motion,
                     const std::string& origin);

}  // namespace sixbar::io
