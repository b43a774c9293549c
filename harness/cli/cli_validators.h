#pragma once
// Option checks CLI11 does not have: numbers that must be finite, and seeds that must fit.

#include <CLI/CLI.hpp>

namespace tts::cli {

// A number in [min, max]; also refuses NaN and infinities, which CLI::Range lets through
// (every comparison with NaN is false).
CLI::Validator FiniteRange(double min, double max);

// An episode seed: decimal digits only, at most 2^64 - 1. (CLI11 reads "-1" into a uint64_t
// as 2^64 - 1 and 2^64 or more as the largest value, without a word.)
CLI::Validator SeedNumber();

// A value, not the next flag: CLI11 hands an option that needs a value the following token
// even when it is a flag (`--scenario --controller idle` reads "--controller" as the scenario
// and then complains that --controller is missing).
CLI::Validator NotAFlag();

}  // namespace tts::cli
