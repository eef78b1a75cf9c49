// Fuzz target: monodromy checkpoints resumed as `sixbar generic --resume` does, with a budget that ends
// the run at once. The input is the checkpoint without its checksum, which the target appends.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "fuzz_support.h"
#include "homotopy/set_file.h"
#include "synthesis/generic_set.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("sixbar-fuzz-" + std::to_string(::getpid()) + ".checkpoint");
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    const std::uint64_t sum = sixbar::homotopy::fnv1a(data, size);
    std::fwrite(data, 1, size, f);
    std::fwrite(&sum, sizeof sum, 1, f);
    std::fclose(f);
  }
  sixbar::synthesis::GenericSetOptions options;
  options.resume = true;
  options.checkpoint = path;
  options.threads = 1;
  options.budget_seconds = 1e-6;
  options.checkpoint_seconds = 1e9;
  sixbar::fuzz::refused_or_read([&] { (void)sixbar::synthesis::compute_generic_set(options); });
  return 0;
}
