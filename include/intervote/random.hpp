#pragma once

#include <cstddef>
#include <cstdint>

namespace intervote {

// The decision's seeded generator. Every random choice in intervote draws from one of these,
// so the same inputs and seed give the same result bit for bit, on any platform. The engine is
// xoshiro256** (Blackman & Vigna) seeded through splitmix64: a decision seeds a fresh generator,
// and the standard's mt19937_64 costs more to seed (2.5 KB of state) than a whole box decision.
// The distributions are written here because the standard library's are implementation-defined.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  // 64 random bits.
  std::uint64_t next();
  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi] (hi only by rounding).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0, without modulo bias.
  std::size_t index(std::size_t n);
  // Standard normal (Box-Muller; each pair of uniforms gives two normals).
  double normal();

 private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace intervote
