#pragma once
// The ledger of a resumable pipeline run (`sixbar design`): DIR/stages.json records, for every finished
// stage, the key of the inputs it was computed from. A stage whose recorded key equals its key now is
// reused from its files; any other is computed again, and recorded once all its files are in place.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace sixbar::io {

// A short, stable fingerprint of text (FNV-1a 64, hex).
std::string fingerprint(const std::string& text);
// The fingerprint of a file's bytes; throws io::InputError naming the file when it cannot be read.
std::string file_fingerprint(const std::filesystem::path& path);

// The key of one joint's generator sweep: the motion file's fingerprint, the sweep's settings, and what else
// decides the choice (candidates::choice_signature: the code's revision, the rank order's margin, the
// refinement), so that a folder made by an older analysis or other settings is not reused.
std::string sweep_key(const std::string& motion_fingerprint, char joint, int sets, double budget_seconds,
                      std::uint64_t seed, double tolerance, const std::string& choice);

class StageLedger {
 public:
  explicit StageLedger(std::filesystem::path dir);  // reads DIR/stages.json when it is there
  bool done(const std::string& stage, const std::string& key) const;
  // Records the stage as finished with `key` (stages.json rewritten atomically).
  void finish(const std::string& stage, const std::string& key);

 private:
  std::filesystem::path file_;
  std::map<std::string, std::string> keys_;
};

}  // namespace sixbar::io
