// Fuzz target: `.sxs` solution sets and checkpoints (docs/solution-set-format.md), the container read by
// homotopy::parse_set_file and the set by synthesis::generic_set_from_file. The input is the file without
// its checksum, which the target appends, so that mutations reach the header and the blocks.
#include <cstring>
#include <vector>

#include "fuzz_support.h"
#include "homotopy/set_file.h"
#include "synthesis/generic_set.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<char> bytes(reinterpret_cast<const char*>(data), reinterpret_cast<const char*>(data) + size);
  const std::uint64_t sum = sixbar::homotopy::fnv1a(bytes.data(), bytes.size());
  bytes.resize(size + 8);
  std::memcpy(bytes.data() + size, &sum, 8);
  sixbar::fuzz::refused_or_read([&] {
    const sixbar::homotopy::SetFile file = sixbar::homotopy::parse_set_file(bytes, "fuzz.sxs");
    const sixbar::synthesis::GenericSet set = sixbar::synthesis::generic_set_from_file(file, "fuzz.sxs");
    (void)set.representative_rows();
  });
  return 0;
}
