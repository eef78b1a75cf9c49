#pragma once
// The functions file (JSON): the Fourier joint functions of the chain, shaped
//   {"joints": {"A": {"order": o, "constant": c, "cos": [a_1 ..], "sin": [b_1 ..]}, "B": .., "C": .., "D": ..}}
// with f(phi) = c + sum a_m cos(m phi) + b_m sin(m phi) (docs/motion-file.md).
#include <filesystem>
#include <string>

#include "io/json_file.h"
#include "trajectory/joint_functions.h"

namespace sixbar::io {

// One joint's series, {"order", "constant", "cos", "sin"}; `where` names it in errors.
Json fourier_series_to_json(const trajectory::FourierSeries& f);
trajectory::FourierSeries parse_fourier_series(const Json& json, const std::string& where);

Json functions_to_json(const trajectory::JointFunctions& functions);
void write_functions_file(const std::filesystem::path& path, const trajectory::JointFunctions& functions);

// Throws InputError naming the joint and field that is missing, mistyped or inconsistent.
trajectory::JointFunctions parse_functions(const Json& json, const std::string& origin);
trajectory::JointFunctions read_functions_file(const std::filesystem::path& path);

}  // namespace sixbar::io
