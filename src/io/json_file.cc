#include "io/json_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <fstream>
#include <sstream>

#include "io/output_folder.h"

namespace sixbar::io {
namespace {

// Converts a byte offset into 1-based line and column numbers.
std::string position_of(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// "line L, column C" of the first occurrence of `token` in `text` outside strings, or "" when not found.
std::string position_of_token(const std::string& text, const std::string& token) {
  std::size_t line = 1, column = 1;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i, ++column;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (text.compare(i, token.size(), token) == 0) {
      return "line " + std::to_string(line) + ", column " + std::to_string(column);
    }
    if (c == '\n') line += 1, column = 1;
    else column += 1;
  }
  return "";
}

std::string type_name(const Json& value) {
  return value.is_null() ? "null" : std::string(value.type_name());
}

// Refuses an object with the same key twice, naming the object's path and the key.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(std::string origin) : origin_(std::move(origin)) {}
  bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
        objects_.push_back({path(), {}, {}});
        break;
      case Json::parse_event_t::object_end:
        if (!objects_.empty()) objects_.pop_back();
        break;
      case Json::parse_event_t::key: {
        const std::string key = parsed.get<std::string>();
        if (!objects_.empty() && !objects_.back().keys.insert(key).second)
          throw InputError(origin_ + ": " + (objects_.back().path.empty() ? "" : objects_.back().path + ": ") +
                           "the key '" + key + "' appears twice");
        if (!objects_.empty()) objects_.back().last_key = key;
        break;
      }
      default: break;
    }
    return true;
  }

 private:
  struct Object {
    std::string path;
    std::set<std::string> keys;
    std::string last_key;
  };
  // The path of a new object: the keys of the objects around it ("chain", "joints.A").
  std::string path() const {
    std::string p;
    for (const Object& o : objects_)
      if (!o.last_key.empty()) p += (p.empty() ? "" : ".") + o.last_key;
    return p;
  }
  std::string origin_;
  std::vector<Object> objects_;
};

}  // namespace

Json parse_json_text(const std::string& text, const std::string& origin) {
  try {
    return Json::parse(text, DuplicateKeyCheck(origin));
  } catch (const Json::parse_error& e) {
    // nlohmann reports the byte just past the offending token.
    std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    auto colon = what.find("error: ");
    std::string reason = colon == std::string::npos ? what : what.substr(colon + 7);
    throw InputError(origin + ": " + position_of(text, byte) + ": malformed JSON: " + reason);
  } catch (const Json::out_of_range& e) {
    // nlohmann refuses numbers that overflow a double (1e999) with out_of_range 406, naming the token.
    const std::string what = e.what();
    const std::size_t open = what.find('\''), close = what.rfind('\'');
    const std::string token = open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const std::string position = token.empty() ? "" : position_of_token(text, token);
    throw InputError(origin + ": " + (position.empty() ? "" : position + ": ") + "number " + token +
                     " is not a finite number (it overflows a double)");
  }
}

std::string read_input_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path.string() + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open file" + (errno ? std::string(": ") + std::strerror(errno) : ""));
  std::ostringstream buffer;
  try {
    buffer << in.rdbuf();
  } catch (const std::exception&) {
    throw InputError(path.string() + ": cannot read file");
  }
  if (in.bad()) throw InputError(path.string() + ": cannot read file");
  return buffer.str();
}

Json load_json_file(const std::filesystem::path& path) { return parse_json_text(read_input_file(path), path.string()); }

void save_json_file(const std::filesystem::path& path, const Json& value) {
  write_file_atomically(path, [&](std::ostream& out) { out << value.dump(2) << '\n'; });
}

std::string field_path(const std::string& where, const std::string& name) {
  return where.find(": ") == std::string::npos ? where + ": " + name : where + "." + name;
}

void require_known_fields(const Json& object, const std::vector<std::string>& known, const std::string& where) {
  if (!object.is_object()) return;
  for (const auto& [key, value] : object.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError(where + ": unknown field '" + key + "' (known: " + list + ")");
  }
}

void refuse_unknown_keys(const Json& object, std::initializer_list<const char*> known, const std::string& where) {
  if (!object.is_object()) throw InputError(where + ": expected an object");
  require_known_fields(object, std::vector<std::string>(known.begin(), known.end()), where);
}

bool has_field(const Json& object, const std::string& name) {
  return object.is_object() && object.contains(name);
}

const Json& require_field(const Json& object, const std::string& name, const std::string& where) {
  if (!object.is_object()) throw InputError(where + ": expected an object, found " + type_name(object));
  auto it = object.find(name);
  if (it == object.end()) throw InputError(where + ": missing field '" + name + "'");
  return *it;
}

double as_finite_number(const Json& value, const std::string& where) {
  if (!value.is_number()) throw InputError(where + ": expected a number, found " + type_name(value));
  double x = value.get<double>();
  if (!std::isfinite(x)) throw InputError(where + ": not a finite number");
  return x;
}

double require_number(const Json& object, const std::string& name, const std::string& where) {
  return as_finite_number(require_field(object, name, where), field_path(where, name));
}

int require_integer(const Json& object, const std::string& name, const std::string& where) {
  const Json& value = require_field(object, name, where);
  if (!value.is_number_integer())
    throw InputError(field_path(where, name) + ": expected an integer, found " + type_name(value));
  const bool fits = value.is_number_unsigned()
                        ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                        : value.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                              value.get<std::int64_t>() <= std::numeric_limits<int>::max();
  if (!fits) throw InputError(field_path(where, name) + ": the integer " + value.dump() + " is too large");
  return value.get<int>();
}

std::string require_string(const Json& object, const std::string& name, const std::string& where) {
  const Json& value = require_field(object, name, where);
  if (!value.is_string())
    throw InputError(field_path(where, name) + ": expected a string, found " + type_name(value));
  return value.get<std::string>();
}

std::vector<double> as_number_array(const Json& value, const std::string& where, int expected_size) {
  if (!value.is_array()) throw InputError(where + ": expected an array, found " + type_name(value));
  if (expected_size >= 0 && static_cast<int>(value.size()) != expected_size)
    throw InputError(where + ": expected " + std::to_string(expected_size) + " entries, found " +
                     std::to_string(value.size()));
  std::vector<double> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i)
    out.push_back(as_finite_number(value[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace sixbar::io
