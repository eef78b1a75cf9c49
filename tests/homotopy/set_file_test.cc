#include "homotopy/set_file.h"

#include <cstring>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "io/input_error.h"

namespace sixbar::homotopy {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("sixbar-" + std::to_string(::getpid()) + "-" + name);
}

TEST(SetFile, RoundTripsHeaderAndBlocks) {
  SetFile file;
  file.header = {{"kind", "test"}, {"count", 3}};
  file.complex_blocks["a"] = {{1, 2}, {3, -4}, {1e-300, 1e300}};
  file.byte_blocks["flags"] = {0, 1, 255};
  auto path = temp_file("roundtrip.sxs");
  write_set_file(path, file);
  SetFile back = read_set_file(path);
  EXPECT_EQ(back.header, file.header);
  EXPECT_EQ(back.complex_blocks, file.complex_blocks);
  EXPECT_EQ(back.byte_blocks, file.byte_blocks);
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path()))  // no temporary left
    EXPECT_NE(entry.path().string().rfind(path.string() + ".tmp", 0), 0u) << entry.path();
  std::filesystem::remove(path);
}

TEST(SetFile, CorruptionAndTruncationAreDetected) {
  SetFile file;
  file.complex_blocks["x"] = std::vector<std::complex<double>>(100, std::complex<double>(0.5, 0.25));
  auto path = temp_file("corrupt.sxs");
  write_set_file(path, file);
  auto size = std::filesystem::file_size(path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 2));
    f.put('\x7f');
  }
  EXPECT_THROW(read_set_file(path), io::InputError);
  write_set_file(path, file);
  std::filesystem::resize_file(path, size - 20);
  EXPECT_THROW(read_set_file(path), io::InputError);
  {
    std::ofstream f(path, std::ios::binary);
    f << "not a set file at all, but long enough to have a header";
  }
  try {
    read_set_file(path);
    ADD_FAILURE() << "accepted a foreign file";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a sixbar solution-set file"), std::string::npos);
  }
  std::filesystem::remove(path);
}

// A file with a valid checksum whose header is `header` and whose blocks are `payload` (bytes).
std::vector<char> with_checksum(const std::string& header, const std::string& payload) {
  std::string bytes(kSetFileMagic, 8);
  const std::uint32_t version = kSetFileVersion, length = static_cast<std::uint32_t>(header.size());
  bytes.append(reinterpret_cast<const char*>(&version), 4).append(reinterpret_cast<const char*>(&length), 4);
  bytes += header + payload;
  const std::uint64_t sum = fnv1a(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), 8);
  return {bytes.begin(), bytes.end()};
}

std::string error_of(const std::vector<char>& bytes) {
  try {
    parse_set_file(bytes, "f.sxs");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

// The checksum says the bytes are as written; these say what was written is a set file (issue 26).
TEST(SetFile, TheBlockListAndTheNumbersAreCheckedBehindAValidChecksum) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::string one(16, '\0');
  std::memcpy(one.data(), &nan, 8);
  EXPECT_EQ(error_of(with_checksum(R"({"blocks":[{"name":"a","type":"complex128","count":1}]})", one)),
            "f.sxs: block 'a': entry 0 is not finite");
  EXPECT_EQ(error_of(with_checksum(R"({"kind":"x"})", "")), "f.sxs: header: missing the list 'blocks'");
  EXPECT_EQ(error_of(with_checksum(R"([1, 2])", "")), "f.sxs: header: expected a JSON object");
  EXPECT_EQ(error_of(with_checksum(R"({"blocks":[{"name":"a","type":"float","count":0}]})", "")),
            "f.sxs: header: blocks[0]: unknown type 'float'");
  EXPECT_EQ(error_of(with_checksum(R"({"blocks":[{"name":"a","type":"uint8","count":-1}]})", "")),
            "f.sxs: header: blocks[0]: expected {\"name\": string, \"type\": string, \"count\": unsigned integer}");
  EXPECT_EQ(error_of(with_checksum(R"({"blocks":[{"name":"a","type":"uint8","count":1},{"name":"a","type":"uint8","count":1}]})", "xy")),
            "f.sxs: header: blocks[1]: the block 'a' is listed twice");
  EXPECT_EQ(error_of(with_checksum(R"({"blocks":[{"name":"a","type":"uint8","count":1}]})", "xyz")),
            "f.sxs: 2 bytes after the last block that no block lists");
  EXPECT_EQ(error_of(with_checksum(R"({"blocks":[{"name":"a","type":"uint8","count":9}]})", "xyz")),
            "f.sxs: block 'a' runs past the end");
  EXPECT_EQ(error_of(with_checksum(R"({"blocks":[{"name":"a","type":"uint8","count":3}]})", "xyz")), "");
}

// Empty blocks (a set of no orbits) round-trip; reading one copied 0 bytes through a null pointer, which
// is undefined behaviour (found by fuzz/fuzz_set_file under UBSan).
TEST(SetFile, EmptyBlocksRoundTrip) {
  SetFile file;
  file.complex_blocks["none"] = {};
  file.byte_blocks["nothing"] = {};
  const auto path = temp_file("empty.sxs");
  write_set_file(path, file);
  const SetFile back = read_set_file(path);
  EXPECT_TRUE(back.complex_blocks.at("none").empty());
  EXPECT_TRUE(back.byte_blocks.at("nothing").empty());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sixbar::homotopy
