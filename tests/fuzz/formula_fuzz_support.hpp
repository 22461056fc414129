#pragma once

// Shared by the formula targets (fuzz_expression, fuzz_contractor): their domain, and the boxes
// and points they draw, deterministically from the formula's text.

#include <algorithm>
#include <array>
#include <cstdint>
#include <string_view>

#include "intervote/geometry/box.hpp"
#include "intervote/random.hpp"

namespace intervote::fuzz {

// x in [-4, 4], y in [0, 10], a circular h in [0, 360).
inline const Domain& formula_domain() {
  static const Domain d({{"x", -4, 4, false}, {"y", 0, 10, false}, {"h", 0, 360, true}});
  return d;
}

// FNV-1a: the boxes and points depend on the text, deterministically.
inline std::uint64_t hash(std::string_view s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s)
    h = (h ^ c) * 1099511628211ull;
  return h;
}

// A box of the domain: component i from a random start, of a random fraction of its width
// (0 gives a point; on the circle the arc may pass the seam).
inline Box random_box(const Domain& d, Rng& rng) {
  Box b;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    const double fraction = std::array{0.0, 1e-9, 0.01, 0.25, 1.0}[rng.index(5)];
    const double w = fraction * c.width();
    if (c.circular) {
      const double lo = c.min + rng.uniform() * c.width();
      b.push_back(w == c.width() ? whole(c) : make_interval(c, lo, wrap(c, lo + w), true, "box"));
    } else {
      const double lo = c.min + rng.uniform() * (c.width() - w);
      b.push_back({lo, std::min(lo + w, c.max)});
    }
  }
  return b;
}

inline Point random_point(const Domain& d, const Box& b, Rng& rng) {
  Point x(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double w = width(d[i], b[i]);
    x[i] = d[i].circular ? wrap(d[i], b[i].lo + rng.uniform() * w)
                         : std::min(b[i].lo + rng.uniform() * w, b[i].hi);
  }
  return x;
}

}  // namespace intervote::fuzz
