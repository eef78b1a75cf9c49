#pragma once
// Reading JSON input files with errors that name the file, the position and the offending field.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/input_error.h"

namespace sixbar::io {

using Json = nlohmann::json;

// Parses a JSON file. Throws InputError("FILE: line L, column C: ...") when it is malformed, unreadable (a
// folder, a missing file), holds a number that overflows a double (1e999, JSON's only way to write
// infinity) or an object with the same key twice (JSON leaves it undefined; the last would silently win).
Json load_json_file(const std::filesystem::path& path);

// The whole of an input file as bytes. Throws InputError("FILE: cannot open file: why") for a missing or
// unreadable file and InputError("FILE: is a folder, not a file") for a folder.
std::string read_input_file(const std::filesystem::path& path);

// Parses JSON text; `origin` names the text in error messages.
Json parse_json_text(const std::string& text, const std::string& origin);

// Writes `value` with two-space indentation; throws InputError when the file cannot be written.
void save_json_file(const std::filesystem::path& path, const Json& value);

// Field access with messages of the form "<where>: field 'name' ...". `where` is a path such as
// "motion.json: chain".
const Json& require_field(const Json& object, const std::string& name, const std::string& where);
bool has_field(const Json& object, const std::string& name);
// Refuses every key of `object` not in `known`: "WHERE: unknown field 'x' (known: a, b)".
void require_known_fields(const Json& object, const std::vector<std::string>& known, const std::string& where);
// The same for a value that must be an object: anything else is refused as "WHERE: expected an object".
void refuse_unknown_keys(const Json& object, std::initializer_list<const char*> known, const std::string& where);
// The item `name` inside `where`: "FILE: name" at the top of a file, "FILE: chain.name" below it (the item
// is never glued onto the file name).
std::string field_path(const std::string& where, const std::string& name);

// A finite number (NaN and infinity are refused).
double require_number(const Json& object, const std::string& name, const std::string& where);
double as_finite_number(const Json& value, const std::string& where);
// An integer that fits an int (10^12 is refused by name, not wrapped).
int require_integer(const Json& object, const std::string& name, const std::string& where);
std::string require_string(const Json& object, const std::string& name, const std::string& where);

// An array of finite numbers; `expected_size` < 0 means any size.
std::vector<double> as_number_array(const Json& value, const std::string& where, int expected_size = -1);

}  // namespace sixbar::io
