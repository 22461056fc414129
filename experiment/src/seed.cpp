#include "intervote/experiment/seed.hpp"

#include <bit>

namespace intervote::experiment {

namespace {
constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;

std::uint64_t combine(std::uint64_t h, std::uint64_t v) {
  return fmix((h ^ v) + kGolden);
}
}  // namespace

std::uint64_t fmix(std::uint64_t z) {
  z ^= z >> 30;
  z *= 0xbf58476d1ce4e5b9ULL;
  z ^= z >> 27;
  z *= 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return z;
}

std::uint64_t stable_hash(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t run_seed(std::uint64_t experiment_seed, std::string_view method, double rate,
                       std::size_t run) {
  std::uint64_t h = fmix(experiment_seed + kGolden);
  h = combine(h, stable_hash(method));
  h = combine(h, std::bit_cast<std::uint64_t>(rate + 0.0));  // + 0.0 turns -0 into +0
  return combine(h, static_cast<std::uint64_t>(run));
}

std::uint64_t world_seed(std::uint64_t experiment_seed, double rate, std::size_t run) {
  std::uint64_t h = fmix(experiment_seed + kGolden);
  h = combine(h, 0x776f726c64ULL);
  h = combine(h, std::bit_cast<std::uint64_t>(rate + 0.0));
  return combine(h, static_cast<std::uint64_t>(run));
}

}  // namespace intervote::experiment
