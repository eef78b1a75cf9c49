#include "io/device_output.h"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include "io/input_error.h"

namespace sixbar::io {

namespace fs = std::filesystem;

StagedFolder::StagedFolder(fs::path folder) : folder_(std::move(folder)) {
  std::error_code error;
  fs::create_directories(folder_, error);
  if (error || !fs::is_directory(folder_))
    throw InputError(folder_.string() + ": cannot create the output folder" + (error ? ": " + error.message() : ""));
  const fs::path probe = folder_ / (".sixbar-probe-" + std::to_string(getpid()));
  {
    std::ofstream out(probe);
    out << "probe\n";
    if (!out) throw InputError(folder_.string() + ": the output folder is not writable");
  }
  fs::remove(probe, error);
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ignored;
  for (const auto& [temporary, final_path] : staged_) fs::remove(temporary, ignored);
}

fs::path StagedFolder::stage(const std::string& name) {
  const fs::path temporary = folder_ / ("." + name + ".tmp-" + std::to_string(getpid()));
  staged_.emplace_back(temporary, folder_ / name);
  return temporary;
}

std::vector<fs::path> StagedFolder::commit() {
  std::vector<fs::path> out;
  for (const auto& [temporary, final_path] : staged_) {
    std::error_code error;
    fs::rename(temporary, final_path, error);
    if (error) throw InputError(final_path.string() + ": cannot move the result into place: " + error.message());
    out.push_back(final_path);
  }
  committed_ = true;
  return out;
}

}  // namespace sixbar::io
