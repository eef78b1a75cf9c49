// io::OutputFolder and the atomic single-file writers: a folder holds the files of one run or of none.
#include "io/output_folder.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <unistd.h>

#include "io/input_error.h"
#include "io/json_file.h"

namespace sixbar::io {
namespace {

namespace fs = std::filesystem;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sixbar_output_folder_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
  // The names in a folder, staging folders included.
  static std::vector<std::string> names(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  fs::path root_;
};

TEST_F(OutputFolderTest, PublishMovesEveryStagedFileIntoPlace) {
  const fs::path dir = root_ / "a" / "b";
  {
    OutputFolder out(dir);
    write(out.file("x.txt"), "new x");
    save_json_file(out.file("y.json"), Json{{"k", 1}});
    EXPECT_FALSE(fs::exists(dir / "x.txt"));  // nothing visible before publish
    out.publish();
  }
  EXPECT_EQ(read(dir / "x.txt"), "new x");
  EXPECT_EQ(load_json_file(dir / "y.json")["k"], 1);
  EXPECT_EQ(names(dir), (std::vector<std::string>{"x.txt", "y.json"}));
}

TEST_F(OutputFolderTest, AFailureBeforePublishLeavesTheOldFilesUntouched) {
  const fs::path dir = root_ / "out";
  fs::create_directories(dir);
  write(dir / "summary.json", "old");
  try {
    OutputFolder out(dir);
    write(out.file("summary.json"), "stub");
    throw std::runtime_error("the computation failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read(dir / "summary.json"), "old");
  EXPECT_EQ(names(dir), (std::vector<std::string>{"summary.json"}));
}

TEST_F(OutputFolderTest, AFileThatWasNeverWrittenStopsThePublishBeforeAnyRename) {
  const fs::path dir = root_ / "out";
  fs::create_directories(dir);
  write(dir / "a.txt", "old a");
  OutputFolder out(dir);
  write(out.file("a.txt"), "new a");
  (void)out.file("b.txt");  // its writer never wrote it
  EXPECT_THROW(out.publish(), InputError);
  EXPECT_EQ(read(dir / "a.txt"), "old a");
}

TEST_F(OutputFolderTest, RefusesAFolderThatCannotBeWrittenBeforeAnyWork) {
  write(root_ / "plain", "a file");
  for (const fs::path& bad : {root_ / "plain", root_ / "plain" / "under", fs::path("/proc/sixbar-no")}) {
    try {
      OutputFolder out(bad);
      FAIL() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(bad.string() + ": cannot write the output folder", 0), 0u) << e.what();
    }
  }
}

TEST_F(OutputFolderTest, RemovesTheStagingFolderOfAKilledRun) {
  const fs::path dir = root_ / "out";
  fs::create_directories(dir / ".sixbar-partial-999999999");  // no such process
  write(dir / ".sixbar-partial-999999999" / "stub.csv", "");
  OutputFolder out(dir);
  out.publish();
  EXPECT_TRUE(names(dir).empty());
}

TEST_F(OutputFolderTest, CheckOutputFileRefusesFoldersAndPathsUnderFiles) {
  write(root_ / "plain", "a file");
  EXPECT_THROW(check_output_file(root_), InputError);
  EXPECT_THROW(check_output_file(root_ / "plain" / "x.sxs"), InputError);
  EXPECT_THROW(check_output_file("/proc/x"), InputError);
  check_output_file(root_ / "new" / "x.sxs");  // creates the folder
  EXPECT_TRUE(fs::is_directory(root_ / "new"));
  EXPECT_TRUE(names(root_ / "new").empty());  // and leaves no probe behind
}

TEST_F(OutputFolderTest, WriteFileAtomicallyKeepsTheOldFileWhenTheWriterThrows) {
  const fs::path p = root_ / "f.json";
  write(p, "old");
  EXPECT_THROW(write_file_atomically(p, [](std::ostream& out) {
                 out << "half";
                 throw std::runtime_error("interrupted");
               }),
               std::runtime_error);
  EXPECT_EQ(read(p), "old");
  EXPECT_EQ(names(root_), (std::vector<std::string>{"f.json"}));
  write_file_atomically(p, [](std::ostream& out) { out << "new"; });
  EXPECT_EQ(read(p), "new");
  EXPECT_THROW(write_file_atomically(root_ / "plain-missing" / "f", [](std::ostream&) {}), InputError);
}

}  // namespace
}  // namespace sixbar::io
