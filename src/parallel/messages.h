#pragma once
// The messages between rank 0 and the serving ranks (docs/mpi.md), private to src/parallel. Every
// message is a byte buffer (MPI_BYTE): rank 0 and the serving ranks run the same binary, so doubles and
// TrackerOptions travel as their bytes, and a path tracked remotely is bitwise the path tracked here.
//
//   control  rank 0 -> r  kControlTag     serve {threads hint, n, m, system name} | release
//   hello    r -> rank 0  kHelloTag       {ok, workers, the served system or what is wrong}
//   batch    rank 0 -> r  kWorkerTag + w  track {options, lockstep, jobs} | shutdown (worker w of rank r)
//   results  r -> rank 0  kWorkerTag + w  {ok, results} | {error message}
//
// Waiting polls with a short sleep instead of OpenMPI's spinning blocking calls: ranks often share cores
// with trackers (mpirun --oversubscribe on one machine), and a spinning wait would take their time.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <mpi.h>

#include "homotopy/path_result.h"
#include "homotopy/remote_tracking.h"
#include "homotopy/tracker.h"

namespace sixbar::parallel::messages {

using homotopy::Complex;

inline constexpr int kControlTag = 1;
inline constexpr int kHelloTag = 2;
inline constexpr int kWorkerTag = 100;  // + worker index

enum class Control : std::int32_t { serve = 1, release = 2 };
enum class Batch : std::int32_t { track = 1, shutdown = 2 };

static_assert(std::is_trivially_copyable_v<homotopy::TrackerOptions>, "TrackerOptions travels as bytes");

class Writer {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_bytes(&value, sizeof(T));
  }
  void put_bytes(const void* data, std::size_t size) {
    if (size == 0) return;
    const std::size_t at = bytes_.size();
    bytes_.resize(at + size);
    std::memcpy(bytes_.data() + at, data, size);
  }
  void put_complex(const Complex* values, std::size_t count) { put_bytes(values, count * sizeof(Complex)); }
  void put_string(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    put_bytes(s.data(), s.size());
  }
  std::vector<char>& bytes() { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class Reader {
 public:
  explicit Reader(const std::vector<char>& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    get_bytes(&value, sizeof(T));
    return value;
  }
  void get_bytes(void* out, std::size_t size) {
    if (size > bytes_.size() - at_) throw std::runtime_error("MPI message shorter than its contents");
    std::memcpy(out, bytes_.data() + at_, size);
    at_ += size;
  }
  void get_complex(Complex* out, std::size_t count) { get_bytes(out, count * sizeof(Complex)); }
  std::string get_string() {
    const auto size = get<std::uint64_t>();
    std::string s(size, '\0');
    get_bytes(s.data(), size);
    return s;
  }

 private:
  const std::vector<char>& bytes_;
  std::size_t at_ = 0;
};

// Sends `bytes` and waits for the send to complete.
void send(const std::vector<char>& bytes, int destination, int tag);
// Receives the next message from `source` with `tag` (MPI_ANY_SOURCE allowed); `from` gets the sender.
std::vector<char> receive(int source, int tag, int* from = nullptr);

// A PathResult as bytes, and back.
void put_result(Writer& w, const homotopy::PathResult& r);
homotopy::PathResult get_result(Reader& r);

}  // namespace sixbar::parallel::messages
