#pragma once
// Running the built `sixbar` binary from a test, as a user would.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>

namespace sixbar::test {

struct CommandRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// A path in single quotes for the shell.
inline std::string shell_quoted(const std::filesystem::path& p) {
  std::string s = "'";  // built by appends: GCC 12 warns falsely (-Wrestrict) on "literal" + temporary
  s += p.string();
  s += "'";
  return s;
}

inline std::string sixbar_binary() { return std::string(SIXBAR_BINARY_DIR) + "/sixbar"; }

// `environment`: assignments for the command's shell line, such as "SIXBAR_CACHE_DIR='/tmp/x' ".
inline CommandRun run_sixbar(const std::string& arguments, const std::string& environment = "") {
  std::string command = environment;  // built by appends: GCC 12 warns falsely (-Wrestrict) on "literal" + temporary
  command += "'";
  command += sixbar_binary();
  command += "' ";
  command += arguments;
  command += " 2>&1";
  CommandRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer;
  std::size_t got;
  while ((got = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.output.append(buffer.data(), got);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// The scratch folders of this process, removed when it exits (kept when SIXBAR_KEEP_TEST_FILES is set, to
// look at what a failed test left).
struct ScratchRoots {
  std::set<std::filesystem::path> roots;
  ~ScratchRoots() {
    if (std::getenv("SIXBAR_KEEP_TEST_FILES")) return;
    std::error_code ignored;
    for (const auto& root : roots) std::filesystem::remove_all(root, ignored);
  }
};
inline ScratchRoots& scratch_roots() {
  static ScratchRoots roots;
  return roots;
}

// A fresh folder for one test, unique per process so concurrent suites do not collide.
inline std::filesystem::path scratch_dir(const std::string& suite, const std::string& name) {
  const auto root = std::filesystem::temp_directory_path() / (suite + "_" + std::to_string(getpid()));
  scratch_roots().roots.insert(root);
  const auto dir = root / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace sixbar::test
