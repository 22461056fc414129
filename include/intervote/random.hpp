#pragma once

#include <cstddef>
#include <cstdint>
#include <random>

namespace intervote {

// The decision's seeded generator. Every random choice in intervote draws from one of these,
// so the same inputs and seed give the same result bit for bit. The engine is the standard's
// mt19937_64 (its sequence is fixed by the standard); the distributions are written here
// because the standard library's are implementation-defined.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) : engine_(seed) {}

  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi] (hi only by rounding).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0, without modulo bias.
  std::size_t index(std::size_t n);
  // Standard normal (Box-Muller).
  double normal();

 private:
  std::mt19937_64 engine_;
};

}  // namespace intervote
