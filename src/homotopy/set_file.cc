#include "homotopy/set_file.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include "io/input_error.h"

namespace sixbar::homotopy {
namespace {

class ChecksumWriter {
 public:
  explicit ChecksumWriter(std::FILE* f) : f_(f) {}
  void write(const void* data, std::size_t size) {
    if (size == 0) return;
    if (std::fwrite(data, 1, size, f_) != size) ok_ = false;
    sum_ = fnv1a(data, size, sum_);
  }
  bool ok() const { return ok_; }
  std::uint64_t sum() const { return sum_; }

 private:
  std::FILE* f_;
  bool ok_ = true;
  std::uint64_t sum_ = 14695981039346656037ull;
};

}  // namespace

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t state) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    state ^= p[i];
    state *= 1099511628211ull;
  }
  return state;
}

void write_set_file(const std::filesystem::path& path, const SetFile& file) {
  nlohmann::json header = file.header;
  nlohmann::json blocks = nlohmann::json::array();
  for (const auto& [name, data] : file.complex_blocks)
    blocks.push_back({{"name", name}, {"type", "complex128"}, {"count", data.size()}});
  for (const auto& [name, data] : file.byte_blocks)
    blocks.push_back({{"name", name}, {"type", "uint8"}, {"count", data.size()}});
  header["blocks"] = blocks;
  std::string text = header.dump();

  std::filesystem::path tmp = path;
  tmp += ".tmp-" + std::to_string(static_cast<long long>(::getpid()));  // two runs never share one
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw io::InputError(path.string() + ": cannot write file");
  ChecksumWriter out(f);
  auto length = static_cast<std::uint32_t>(text.size());
  out.write(kSetFileMagic, 8);
  out.write(&kSetFileVersion, sizeof kSetFileVersion);
  out.write(&length, sizeof length);
  out.write(text.data(), text.size());
  // Blocks in the order listed in the header: complex blocks, then byte blocks (std::map order).
  for (const auto& [name, data] : file.complex_blocks) out.write(data.data(), data.size() * sizeof data[0]);
  for (const auto& [name, data] : file.byte_blocks) out.write(data.data(), data.size());
  std::uint64_t sum = out.sum();
  bool ok = out.ok() && std::fwrite(&sum, sizeof sum, 1, f) == 1;
  ok = std::fflush(f) == 0 && ok;
  ok = ::fsync(fileno(f)) == 0 && ok;
  ok = std::fclose(f) == 0 && ok;
  if (!ok) {
    std::filesystem::remove(tmp);
    throw io::InputError(path.string() + ": write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);  // no temporary left behind (issue 26)
    throw io::InputError(path.string() + ": cannot replace file: " + ec.message());
  }
}

namespace {

// One entry of the header's "blocks" list, checked: a unique name, a known type, a count.
struct BlockEntry {
  std::string name;
  bool complex;
  std::size_t count;
};

std::vector<BlockEntry> block_entries(const nlohmann::json& header, const std::string& where) {
  if (!header.is_object()) throw io::InputError(where + "header: expected a JSON object");
  const auto it = header.find("blocks");
  if (it == header.end() || !it->is_array()) throw io::InputError(where + "header: missing the list 'blocks'");
  std::vector<BlockEntry> entries;
  std::size_t k = 0;
  for (const nlohmann::json& b : *it) {
    const std::string item = where + "header: blocks[" + std::to_string(k) + "]: ";
    const auto name = b.is_object() ? b.find("name") : b.end(), type_it = b.is_object() ? b.find("type") : b.end(),
               count = b.is_object() ? b.find("count") : b.end();
    if (name == b.end() || !name->is_string() || type_it == b.end() || !type_it->is_string() || count == b.end() ||
        !count->is_number_unsigned())
      throw io::InputError(item + "expected {\"name\": string, \"type\": string, \"count\": unsigned integer}");
    const std::string type = type_it->get<std::string>();
    if (type != "complex128" && type != "uint8") throw io::InputError(item + "unknown type '" + type + "'");
    BlockEntry e{name->get<std::string>(), type == "complex128", count->get<std::size_t>()};
    for (const auto& other : entries)
      if (other.name == e.name) throw io::InputError(item + "the block '" + e.name + "' is listed twice");
    entries.push_back(std::move(e));
    ++k;
  }
  return entries;
}

}  // namespace

SetFile read_set_file(const std::filesystem::path& path) {
  const std::string where = path.string() + ": ";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw io::InputError(where + "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::InputError(path.string() + ": cannot open file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw io::InputError(where + "cannot read file: " + ec.message());
  std::vector<char> bytes(static_cast<std::size_t>(size));
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    throw io::InputError(where + "cannot read file");
  return parse_set_file(bytes, path.string());
}

SetFile parse_set_file(const std::vector<char>& bytes, const std::string& origin) {
  const std::string where = origin + ": ";
  if (bytes.size() < 16 + 8 || std::memcmp(bytes.data(), kSetFileMagic, 8) != 0)
    throw io::InputError(where + "not a sixbar solution-set file");
  std::uint32_t version, length;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&length, bytes.data() + 12, 4);
  if (version != kSetFileVersion)
    throw io::InputError(where + "format version " + std::to_string(version) + " is not supported (this sixbar reads " +
                     std::to_string(kSetFileVersion) + ")");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (fnv1a(bytes.data(), bytes.size() - 8) != stored)
    throw io::InputError(where + "checksum mismatch: the file is truncated or corrupted");
  if (16 + std::size_t{length} > bytes.size() - 8) throw io::InputError(where + "truncated header");

  SetFile file;
  try {
    file.header = nlohmann::json::parse(bytes.begin() + 16, bytes.begin() + 16 + length);
  } catch (const nlohmann::json::exception& e) {
    throw io::InputError(where + "unreadable header: " + e.what());
  }
  std::size_t offset = 16 + length;
  const std::size_t end = bytes.size() - 8;
  for (const BlockEntry& block : block_entries(file.header, where)) {
    const std::size_t width = block.complex ? sizeof(std::complex<double>) : 1;
    if (block.count > (end - offset) / width) throw io::InputError(where + "block '" + block.name + "' runs past the end");
    if (block.complex) {
      auto& data = file.complex_blocks[block.name];
      data.resize(block.count);
      // An empty block has no storage: memcpy from or to a null pointer is undefined even for 0 bytes
      // (found by fuzz/fuzz_set_file; a set of 0 orbits has an empty block).
      if (block.count > 0) std::memcpy(data.data(), bytes.data() + offset, block.count * width);
      // Every number sixbar stores is finite: a NaN or an infinity is corruption, whatever the checksum says.
      for (std::size_t i = 0; i < data.size(); ++i)
        if (!std::isfinite(data[i].real()) || !std::isfinite(data[i].imag()))
          throw io::InputError(where + "block '" + block.name + "': entry " + std::to_string(i) + " is not finite");
    } else {
      auto& data = file.byte_blocks[block.name];
      data.assign(bytes.begin() + static_cast<std::ptrdiff_t>(offset),
                  bytes.begin() + static_cast<std::ptrdiff_t>(offset + block.count));
    }
    offset += block.count * width;
  }
  if (offset != end)
    throw io::InputError(where + std::to_string(end - offset) + " bytes after the last block that no block lists");
  file.header.erase("blocks");
  return file;
}

}  // namespace sixbar::homotopy
