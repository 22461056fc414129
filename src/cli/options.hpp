#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

namespace intervote::cli {

// A check for a whole-number option in [lo, hi] whose refusal names the range plainly
// ("--runs: -1 is not a whole number from 1 to 1000000000"; CLI11's own range checks print the
// bounds as doubles of 300 digits). hi at its largest reads "of lo or more".
CLI::Validator whole_number(std::uint64_t lo,
                            std::uint64_t hi = std::numeric_limits<std::uint64_t>::max());

// "1 run", "2 runs": a count and its noun, singular or plural (the plural adds "s").
std::string count_of(std::uint64_t n, const std::string& noun);

}  // namespace intervote::cli
