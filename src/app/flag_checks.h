#pragma once
// Validators of sixbar's flags. A refused value is a CLI::ValidationError whose message reads "--FLAG: what
// is wrong"; main.cc reports it as bad input (exit 2, docs/robustness.md). They replace CLI11's own
// validators, whose messages print DBL_MAX in full, and its conversions, which wrap negative seeds and
// clamp overflowing ones.
#include <string>

#include <CLI/CLI.hpp>

namespace sixbar::app {

// Refuses "": an empty path would otherwise mean "the default" (`--motion ""`).
CLI::Validator non_empty();
// A finite number greater than zero.
CLI::Validator positive_number();
// A finite number (no nan, inf, or 1e999).
CLI::Validator finite_number();
// An unsigned 64-bit decimal integer (a seed): no sign, no overflow.
CLI::Validator unsigned_integer();
// 0 (all cores), else 1 up to max_threads(). A few threads more than cores are allowed, so that a result
// can be checked to be the same on 2 threads on a 1-core machine; 100000 of them would exhaust the machine
// before any work is done (docs/robustness.md, "Threads").
CLI::Validator thread_count();

// The cores of this machine (concurrency::available_cores).
int available_cores();
// The most threads a --threads flag accepts: kThreadsPerCore a core, and never fewer than kMinThreadCeiling.
inline constexpr int kThreadsPerCore = 4;
inline constexpr int kMinThreadCeiling = 16;
int max_threads();

}  // namespace sixbar::app
