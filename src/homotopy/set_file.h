#pragma once
// The container format of sixbar's binary solution sets and checkpoints (docs/solution-set-format.md):
// a magic string, a format version, a JSON header, named blocks of complex numbers and of bytes, and a
// 64-bit FNV-1a checksum of everything before it. Written to a temporary file, flushed and renamed, so a
// reader sees either the old file or the new one, never a torn write (a run killed with -9 loses nothing
// that a completed write had saved).
#include <complex>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sixbar::homotopy {

struct SetFile {
  nlohmann::json header = nlohmann::json::object();  // free-form metadata; "blocks" is reserved
  std::map<std::string, std::vector<std::complex<double>>> complex_blocks;
  std::map<std::string, std::vector<std::uint8_t>> byte_blocks;
};

inline constexpr char kSetFileMagic[9] = "SIXBARSS";
inline constexpr std::uint32_t kSetFileVersion = 1;

// Atomic write (temporary file + fsync + rename). Throws io::InputError when the file cannot be written.
void write_set_file(const std::filesystem::path& path, const SetFile& file);

// Reads and verifies a file written by write_set_file. Throws io::InputError naming the file when it is
// missing, not a sixbar set file, of an unknown version, truncated, or when its checksum does not match.
SetFile read_set_file(const std::filesystem::path& path);
// The same checks on the bytes of a file; `origin` names it in messages (the fuzz target's entry).
SetFile parse_set_file(const std::vector<char>& bytes, const std::string& origin);

// 64-bit FNV-1a, continuing from `state`.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t state = 14695981039346656037ull);

}  // namespace sixbar::homotopy
