#include "io/output_folder.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include "io/input_error.h"

namespace sixbar::io {
namespace {

namespace fs = std::filesystem;

constexpr const char* kStagingPrefix = ".sixbar-partial-";

std::string pid_text() { return std::to_string(static_cast<long long>(::getpid())); }

// Creates `folder` (and its parents) or explains why it cannot be an output folder.
void make_folder(const fs::path& folder, const std::string& what) {
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    throw InputError(folder.string() + ": cannot write the " + what + ": it is a file, not a folder");
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder))
    throw InputError(folder.string() + ": cannot write the " + what + ": " +
                     (ec ? ec.message() : std::string("cannot create it")));
}

// A staging folder of a process that no longer runs (a killed run): safe to remove.
bool is_abandoned(const fs::path& entry) {
  const std::string name = entry.filename().string();
  if (name.rfind(kStagingPrefix, 0) != 0) return false;
  const std::string digits = name.substr(std::strlen(kStagingPrefix));
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return false;
  const auto pid = static_cast<pid_t>(std::stol(digits));
  return pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH;
}

void sync_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

OutputFolder::OutputFolder(fs::path folder) : folder_(std::move(folder)) {
  if (folder_.empty()) throw InputError("the output folder is an empty path");
  make_folder(folder_, "output folder");
  std::error_code ec;
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec))
    if (is_abandoned(it->path())) fs::remove_all(it->path(), ec);
  staging_ = folder_ / (kStagingPrefix + pid_text());
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec)
    throw InputError(folder_.string() + ": cannot write the output folder: " +
                     (ec ? ec.message() : std::string("cannot create a file in it")));
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
}

fs::path OutputFolder::file(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    throw std::invalid_argument("OutputFolder::file: '" + name + "' is not a plain file name");
  for (const auto& n : names_)
    if (n == name) return staging_ / name;
  names_.push_back(name);
  return staging_ / name;
}

void OutputFolder::publish() {
  if (published_) return;
  std::error_code ec;
  for (const auto& name : names_)
    if (!fs::is_regular_file(staging_ / name, ec))
      throw InputError(path(name).string() + ": was not written");
  for (const auto& name : names_) sync_file(staging_ / name);
  for (const auto& name : names_) {
    fs::rename(staging_ / name, folder_ / name, ec);
    if (ec) throw InputError(path(name).string() + ": cannot replace the file: " + ec.message());
  }
  published_ = true;
  fs::remove_all(staging_, ec);
  sync_file(folder_);
}

void check_output_file(const fs::path& path) {
  if (path.empty()) throw InputError("the output file is an empty path");
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw InputError(path.string() + ": cannot write the file: it is a folder");
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  make_folder(parent, "folder of " + path.filename().string());
  // A probe proves the folder writable where access(2) would not (root, read-only mounts).
  const fs::path probe = parent / (".sixbar-probe-" + pid_text());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) throw InputError(path.string() + ": cannot write the file: " + std::strerror(errno));
  ::close(fd);
  fs::remove(probe, ec);
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  if (path.empty()) throw InputError("the output file is an empty path");
  fs::path tmp = path;
  tmp += ".tmp-" + pid_text();
  struct Cleanup {
    const fs::path& p;
    bool armed = true;
    ~Cleanup() {
      std::error_code ec;
      if (armed) fs::remove(p, ec);
    }
  } cleanup{tmp};
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path.string() + ": cannot write the file: " + std::strerror(errno));
    write(out);
    out.flush();
    if (!out) throw InputError(path.string() + ": write failed (disk full?)");
  }
  sync_file(tmp);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw InputError(path.string() + ": cannot replace the file: " + ec.message());
  cleanup.armed = false;
}

}  // namespace sixbar::io
