// Expression strings compiled by intervote::nlopt (expression.hpp).
//
// Input: the formula's text, over a fixed domain x in [-4, 4], y in [0, 10] and a circular h in
// [0, 360). A formula that does not compile must be refused with InputError (anything else is a
// finding). One that compiles is evaluated over a few boxes (the whole domain, small boxes, single
// points, an arc through the seam) and at sampled points of each: the box's enclosure must hold
// the point's double value; a NaN (undefined) point needs an enclosure marked maybe undefined, as
// does a finite value outside it (a point that went through an infinite intermediate value is
// undefined, see enclosure.hpp). For a predicate, value() (1 or 0) must agree with the sign of
// evaluate() (g <= 0 form) wherever g is finite and not 0.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "intervote/box.hpp"
#include "intervote/error.hpp"
#include "intervote/nlopt/expression.hpp"
#include "intervote/random.hpp"

namespace {

using namespace intervote;

const Domain& domain() {
  static const Domain d({{"x", -4, 4, false}, {"y", 0, 10, false}, {"h", 0, 360, true}});
  return d;
}

// FNV-1a: the boxes and points depend on the text, deterministically.
std::uint64_t hash(std::string_view s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s)
    h = (h ^ c) * 1099511628211ull;
  return h;
}

// A box of the domain: component i from a random start, of a random fraction of its width
// (0 gives a point; on the circle the arc may pass the seam).
Box random_box(const Domain& d, Rng& rng) {
  Box b;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    const double fraction = std::array{0.0, 1e-9, 0.01, 0.25, 1.0}[rng.index(5)];
    const double w = fraction * c.width();
    if (c.circular) {
      const double lo = c.min + rng.uniform() * c.width();
      b.push_back(make_interval(c, lo, w == c.width() ? lo + w : wrap(c, lo + w), true, "box"));
    } else {
      const double lo = c.min + rng.uniform() * (c.width() - w);
      b.push_back({lo, std::min(lo + w, c.max)});
    }
  }
  return b;
}

Point random_point(const Domain& d, const Box& b, Rng& rng) {
  Point x(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double w = width(d[i], b[i]);
    x[i] = d[i].circular ? wrap(d[i], b[i].lo + rng.uniform() * w)
                         : std::min(b[i].lo + rng.uniform() * w, b[i].hi);
  }
  return x;
}

void check_point(const nlopt::Expression& e, const nlopt::Enclosure& box_value, const Point& x) {
  const double g = e.evaluate(x);
  if (std::isnan(g)) {
    FUZZ_CHECK(box_value.maybe_undefined());
  } else if (!box_value.contains(g)) {
    FUZZ_CHECK(box_value.maybe_undefined());
  }
  if (e.is_predicate() && std::isfinite(g) && g != 0) {
    const double v = e.value(x);
    FUZZ_CHECK(v == (g < 0 ? 1.0 : 0.0));
  }
}

void check(const nlopt::Expression& e, std::uint64_t seed) {
  const Domain& d = domain();
  Rng rng(seed);
  std::vector<Box> boxes{whole(d), Box{{1, 1}, {0, 10}, {350, 10}}};
  for (int k = 0; k < 6; ++k)
    boxes.push_back(random_box(d, rng));
  for (const Box& b : boxes) {
    FUZZ_CHECK(valid_box(d, b, /*within_domain=*/true));
    const nlopt::Enclosure v = e.enclose(b);
    for (int s = 0; s < 24; ++s)
      check_point(e, v, random_point(d, b, rng));
    Point lo(d.size()), hi(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
      lo[i] = b[i].lo;
      hi[i] = d[i].circular ? wrap(d[i], b[i].hi) : b[i].hi;
    }
    check_point(e, v, lo);
    check_point(e, v, hi);
    check_point(e, v, midpoint(d, b));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 512) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::optional<nlopt::Expression> e;
  try {
    e.emplace(domain(), text, "where");
  } catch (const InputError&) {
    return 0;  // a refused formula: the contract for bad input
  }
  check(*e, hash(text));
  return 0;
}
