#pragma once

// A box as plain ranges of representatives. A function of a circular component is read at the
// component's representative in [min, max), so an arc through the seam ([350, 10]) is the two
// ranges [350, 360] and [0, 10], and an arc ending at the seam ([300, 360]) is [300, 360] and
// the point 0. Evaluating every combination and joining the results is sound for any function,
// periodic or not.

#include <cstddef>
#include <span>

#include "intervote/detail/small_vector.hpp"

#include "intervote/geometry/box.hpp"
#include "intervote/nlopt/enclosure.hpp"

namespace intervote::nlopt::detail {

using Enclosures = boost::container::small_vector<Enclosure, 4>;

// Calls f(std::span<const Enclosure>) for each part of b (at most 2^k for k split arcs among
// `reads`, the components the function reads); stops when f returns false.
template <class F>
void for_each_part(const Domain& d, const Box& b, std::span<const std::size_t> reads, F f) {
  Enclosures x(b.size());
  Enclosures second(b.size());
  boost::container::small_vector<std::size_t, 4> split;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Component& c = d[i];
    const Interval& v = b[i];
    x[i] = Enclosure(v.lo, v.hi);
    if (!c.circular) continue;
    bool read = false;
    for (std::size_t r : reads)
      read = read || r == i;
    if (!read) continue;
    if (v == whole(c)) continue;  // [min, max] holds every representative
    if (v.lo <= v.hi && v.hi < c.max) continue;
    x[i] = Enclosure(v.lo, c.max);
    second[i] = Enclosure(c.min, v.lo <= v.hi ? c.min : v.hi);
    split.push_back(i);
  }
  const std::size_t n = std::size_t{1} << split.size();
  Enclosures part = x;
  for (std::size_t mask = 0; mask < n; ++mask) {
    for (std::size_t k = 0; k < split.size(); ++k)
      part[split[k]] = (mask >> k) & 1 ? second[split[k]] : x[split[k]];
    if (!f(std::span<const Enclosure>(part.data(), part.size()))) return;
  }
}

}  // namespace intervote::nlopt::detail
