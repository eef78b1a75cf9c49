#pragma once
// The output folder of `sixbar device` and `sixbar simulate`: checked writable before any long work, and
// filled atomically -- every file is written under a temporary name and renamed into place only when all
// of them are written, so the folder holds one run's results or the previous ones, never a mix.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sixbar::io {

class StagedFolder {
 public:
  // Creates the folder and writes and removes a probe file; throws InputError naming it when it cannot.
  explicit StagedFolder(std::filesystem::path folder);
  ~StagedFolder();  // removes the temporary files of an uncommitted run
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // The temporary path to write `name` to; `name` is the final file name inside the folder.
  std::filesystem::path stage(const std::string& name);
  // Renames every staged file to its final name; returns the final paths.
  std::vector<std::filesystem::path> commit();

  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;  // temporary, final
  bool committed_ = false;
};

}  // namespace sixbar::io
