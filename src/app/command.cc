#include "app/command.h"

#include <filesystem>
#include <utility>

#include <unistd.h>

namespace sixbar::app {

std::vector<Command>& registered_commands() {
  static std::vector<Command> commands;
  return commands;
}

CommandRegistration::CommandRegistration(Command command) {
  registered_commands().push_back(std::move(command));
}

std::string data_path(const std::string& relative) {
  namespace fs = std::filesystem;
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("SIXBAR_DATA_DIR")) roots.emplace_back(env);
  char exe[4096];
  ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (len > 0) {
    exe[len] = '\0';
    fs::path dir = fs::path(exe).parent_path();
    roots.push_back(dir / "data");
    roots.push_back(dir.parent_path() / "data");
    roots.push_back(dir.parent_path() / "share" / "sixbar" / "data");
  }
  roots.emplace_back(SIXBAR_SOURCE_DATA_DIR);
  for (const auto& root : roots)
    if (fs::exists(root / relative)) return (root / relative).string();
  return (fs::path(SIXBAR_SOURCE_DATA_DIR) / relative).string();
}

}  // namespace sixbar::app
