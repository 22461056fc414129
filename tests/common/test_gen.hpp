#pragma once

// The random source of the property tests: fixed seeds, and the same draws on every platform
// (std::mt19937_64's output is specified; no std:: distribution, whose results are not).

#include <cstdint>
#include <random>

namespace intervote::test_support {

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : engine_(seed) {}
  double u() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uni(double lo, double hi) { return lo + (hi - lo) * u(); }
  // Uniform integer in [lo, hi].
  long integer(long lo, long hi) {
    return lo + static_cast<long>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return u() < p; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace intervote::test_support
