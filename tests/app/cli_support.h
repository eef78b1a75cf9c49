#pragma once
// Running the built `sixbar` binary from a test, as a user would.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace sixbar::test {

struct CommandRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

inline std::string sixbar_binary() { return std::string(SIXBAR_BINARY_DIR) + "/sixbar"; }

inline CommandRun run_sixbar(const std::string& arguments) {
  std::string command = "'";  // built by appends: GCC 12 warns falsely (-Wrestrict) on "literal" + temporary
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

// A fresh folder for one test, unique per process so concurrent suites do not collide.
inline std::filesystem::path scratch_dir(const std::string& suite, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / (suite + "_" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace sixbar::test
