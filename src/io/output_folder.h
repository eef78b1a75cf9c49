#pragma once
// Outputs that are checked before the long work and published all at once (docs/robustness.md): a
// command opens its OutputFolder (or checks its one output file) before it computes anything, writes
// every file into the folder's staging area, and publishes them by rename when all are complete. A
// failure, an exception or a killed run leaves the folder as it was: no partial or stub file.
//
//   io::OutputFolder out(flags.out);            // throws InputError now if it cannot be written
//   ... minutes of work ...
//   io::save_json_file(out.file("summary.json"), json);
//   write_csv(out.file("solutions.csv"));
//   out.publish();                              // every file renamed into place
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace sixbar::io {

class OutputFolder {
 public:
  // Creates `folder` if needed and a staging folder `folder/.sixbar-partial-PID` in it, removing the
  // staging folders that killed runs left behind. Throws InputError("FOLDER: cannot write the output
  // folder: why") when the folder is a file, lies under a file, or cannot be created or written.
  explicit OutputFolder(std::filesystem::path folder);
  // Removes the staging folder (and what was staged) unless publish() ran.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Where to write the output `name` (a plain file name) until publish(); publish() moves it to path(name).
  std::filesystem::path file(const std::string& name);
  // The final place of `name`, for messages.
  std::filesystem::path path(const std::string& name) const { return folder_ / name; }
  const std::filesystem::path& folder() const { return folder_; }

  // Renames every file staged with file() into the folder, replacing files of the same names, and removes
  // the staging folder. Throws InputError when a staged file is missing (its writer failed silently) or
  // a rename fails; before the first rename, so that nothing is replaced unless all files exist.
  void publish();

 private:
  std::filesystem::path folder_, staging_;
  std::vector<std::string> names_;
  bool published_ = false;
};

// Checks before the long work that `path` can be written as one file: its folder exists (or is created)
// and is writable, and `path` is not a folder. Throws InputError("PATH: cannot write ...: why").
void check_output_file(const std::filesystem::path& path);

// Writes one file atomically: `write` fills a temporary sibling (PATH.tmp-PID), which is flushed, synced
// and renamed onto `path`. Throws InputError naming `path` when it cannot be written; the temporary is
// removed on every failure, including an exception from `write`.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace sixbar::io
