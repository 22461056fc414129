#include "intervote/random.hpp"

#include <cmath>
#include <numbers>

namespace intervote {

std::size_t Rng::index(std::size_t n) {
  // Rejection keeps every index equally likely.
  const std::uint64_t range = static_cast<std::uint64_t>(n);
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;
  std::uint64_t x;
  do
    x = engine_();
  while (x >= limit);
  return static_cast<std::size_t>(x % range);
}

double Rng::normal() {
  double u = uniform();
  while (u == 0.0)
    u = uniform();
  const double v = uniform();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
}

}  // namespace intervote
