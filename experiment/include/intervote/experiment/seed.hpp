#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace intervote::experiment {

// The seed of one run's decisions, derived from the experiment's seed and the run's identity, so a
// run's result does not depend on the order, thread or shard that computes it. The derivation is
// part of the results format and never changes (tests pin values computed independently):
//
//   fmix(z)       = z ^= z >> 30; z *= 0xbf58476d1ce4e5b9; z ^= z >> 27; z *= 0x94d049bb133111eb;
//                   z ^= z >> 31                     (the splitmix64 finaliser, mod 2^64)
//   combine(h, v) = fmix((h ^ v) + 0x9e3779b97f4a7c15)
//   h             = fmix(experiment_seed + 0x9e3779b97f4a7c15)
//   h             = combine(h, stable_hash(method))
//   h             = combine(h, bits(rate))           (IEEE-754 binary64 pattern; -0 counts as +0)
//   run_seed      = combine(h, run)
std::uint64_t run_seed(std::uint64_t experiment_seed, std::string_view method, double rate,
                       std::size_t run);

// The seed of a run's world (placement, obstacles and their moves): the same for every method
// at a (rate, run), so methods meet the same worlds (common random numbers). Part of the
// results format, like run_seed:
//
//   h          = fmix(experiment_seed + 0x9e3779b97f4a7c15)
//   h          = combine(h, 0x776f726c64)         ("world" in ASCII: apart from run_seed's h)
//   h          = combine(h, bits(rate))
//   world_seed = combine(h, run)
std::uint64_t world_seed(std::uint64_t experiment_seed, double rate, std::size_t run);

// 64-bit FNV-1a over the bytes of text: stable across platforms and runs, unlike std::hash.
std::uint64_t stable_hash(std::string_view text);

// The splitmix64 finaliser (a bijection of 64-bit words).
std::uint64_t fmix(std::uint64_t z);

}  // namespace intervote::experiment
