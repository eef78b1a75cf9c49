#pragma once
// Reading JSON input files with errors that name the file, the position and the offending field.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/input_error.h"

namespace sixbar::io {

using Json = nlohmann::json;

// Parses a JSON file. Throws InputError("FILE: line L, column C: ...") when it is malformed, unreadable, or
// holds a number that overflows a double (1e999, JSON's only way to write infinity).
Json load_json_file(const std::filesystem::path& path);

// Parses JSON text; `origin` names the text in error messages.
Json parse_json_text(const std::string& text, const std::string& origin);

// Writes `value` with two-space indentation; throws InputError when the file cannot be written.
void save_json_file(const std::filesystem::path& path, const Json& value);

// Field access with messages of the form "<where>: field 'name' ...". `where` is a path such as
// "motion.json: chain".
const Json& require_field(const Json& object, const std::string& name, const std::string& where);
bool has_field(const Json& object, const std::string& name);

// A finite number (NaN and infinity are refused).
double require_number(const Json& object, const std::string& name, const std::string& where);
double as_finite_number(const Json& value, const std::string& where);
int require_integer(const Json& object, const std::string& name, const std::string& where);
std::string require_string(const Json& object, const std::string& name, const std::string& where);

// An array of finite numbers; `expected_size` < 0 means any size.
std::vector<double> as_number_array(const Json& value, const std::string& where, int expected_size = -1);

}  // namespace sixbar::io
