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
// 0 (all cores) up to the cores of this machine: more threads than cores only slow the lockstep
// trackers down, and 100000 of them exhaust the machine before any work is done.
CLI::Validator thread_count();

// The cores the thread count is bounded by (concurrency::available_cores).
int available_cores();

}  // namespace sixbar::app
