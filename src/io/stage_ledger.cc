#include "io/stage_ledger.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "io/input_error.h"
#include "io/json_file.h"

namespace sixbar::io {

std::string fingerprint(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::string file_fingerprint(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return fingerprint(bytes.str());
}

std::string sweep_key(const std::string& motion_fingerprint, char joint, int sets, double budget_seconds,
                      std::uint64_t seed, double tolerance, const std::string& choice) {
  char settings[200];
  std::snprintf(settings, sizeof settings, " %c %d %.17g %llu %.17g ", joint, sets, budget_seconds,
                static_cast<unsigned long long>(seed), tolerance);
  return fingerprint(motion_fingerprint + settings + choice);
}

StageLedger::StageLedger(std::filesystem::path dir) : file_(std::move(dir) / "stages.json") {
  if (!std::filesystem::exists(file_)) return;
  const Json json = load_json_file(file_);
  if (!json.is_object()) throw InputError(file_.string() + ": expected an object of stage keys");
  for (const auto& [stage, key] : json.items()) {
    if (!key.is_string()) throw InputError(file_.string() + ": " + stage + ": expected a key string");
    keys_[stage] = key.get<std::string>();
  }
}

bool StageLedger::done(const std::string& stage, const std::string& key) const {
  const auto it = keys_.find(stage);
  return it != keys_.end() && it->second == key;
}

void StageLedger::finish(const std::string& stage, const std::string& key) {
  keys_[stage] = key;
  Json json = Json::object();
  for (const auto& [s, k] : keys_) json[s] = k;
  save_json_file(file_, json);
}

}  // namespace sixbar::io
