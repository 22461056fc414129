#include "options.hpp"

#include <charconv>

namespace intervote::cli {

CLI::Validator whole_number(std::uint64_t lo, std::uint64_t hi) {
  const std::string range = hi == std::numeric_limits<std::uint64_t>::max()
                                ? "of " + std::to_string(lo) + " or more"
                                : "from " + std::to_string(lo) + " to " + std::to_string(hi);
  auto check = [lo, hi, range](std::string& text) -> std::string {
    std::uint64_t v = 0;
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, v);  // no sign, no fraction, no exponent
    if (text.empty() || r.ptr != end || r.ec != std::errc{} || v < lo || v > hi)
      return (text.empty() ? "''" : text) + " is not a whole number " + range;
    return {};
  };
  // No description: the option's own help text gives the range.
  return CLI::Validator(check, "", "whole number");
}

std::string count_of(std::uint64_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

}  // namespace intervote::cli
