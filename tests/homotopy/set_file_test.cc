#include "homotopy/set_file.h"

#include <fstream>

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
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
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

}  // namespace
}  // namespace sixbar::homotopy
