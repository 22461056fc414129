// Expression strings compiled by intervote::nlopt (expression.hpp).
//
// Input: the formula's text, over a fixed domain x in [-4, 4], y in [0, 10] and a circular h in
// [0, 360). A formula that does not compile must be refused with InputError (anything else is a
// finding). One that compiles is evaluated over a few boxes (the whole domain, small boxes, single
// points, an arc through the seam) and at sampled points of each, with the point's own certified
// enclosure (the box of that one point) as the reference: where the point is defined, the box's
// enclosure meets it (both hold the exact value there) and the double value lies in it up to the
// rounding it accounts for (point evaluation is the double rounding of the formula, so it may
// leave the box's enclosure by an ulp: expression.hpp); a NaN or undefined point needs the box's
// enclosure marked maybe undefined. For a predicate, value() (1 or 0) agrees with the sign of
// evaluate() (g <= 0 form) wherever g is finite and not 0.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <vector>

#include "formula_fuzz_support.hpp"
#include "fuzz_support.hpp"
#include "intervote/error.hpp"
#include "intervote/geometry/box.hpp"
#include "intervote/nlopt/expression.hpp"
#include "intervote/random.hpp"

namespace {

using namespace intervote;
using fuzz::hash;
using fuzz::random_box;
using fuzz::random_point;

const Domain& domain() {
  return fuzz::formula_domain();
}

// Units in the last place of the larger bound.
double ulp(const nlopt::Enclosure& v) {
  const double m = std::max(std::fabs(v.lower()), std::fabs(v.upper()));
  return std::nextafter(m, HUGE_VAL) - m;
}

void check_point(const Domain& d, const nlopt::Expression& e, const nlopt::Enclosure& box_value,
                 const Point& x) {
  const double g = e.evaluate(x);
  // The certified enclosure at x itself: it and the box's both hold the exact value at x.
  Box at;
  for (std::size_t i = 0; i < d.size(); ++i)
    at.push_back({x[i], x[i]});
  const nlopt::Enclosure exact = e.enclose(at);
  if (fuzz::verbose())  // to read a finding
    std::fprintf(
        stderr, "%s at (%.17g, %.17g, %.17g): %.17g in [%.17g, %.17g] (box [%.17g, %.17g]%s)\n",
        e.text().c_str(), x[0], x[1], x[2], g, exact.lower(), exact.upper(), box_value.lower(),
        box_value.upper(), box_value.maybe_undefined() ? " maybe undefined" : "");
  if (std::isnan(g) || exact.empty()) FUZZ_CHECK(box_value.maybe_undefined());
  if (exact.empty() || exact.maybe_undefined()) return;
  // x is defined: the box's enclosure meets the point's (both hold its exact value) ...
  FUZZ_CHECK(!box_value.empty());
  FUZZ_CHECK(box_value.lower() <= exact.upper() && exact.lower() <= box_value.upper());
  // ... and the double value is the exact one up to rounding, which the point's enclosure
  // bounds (its width is the rounding it accumulated; libm functions add a few ulps).
  if (std::isfinite(g) && !exact.contains(g)) {
    FUZZ_CHECK(std::isfinite(exact.lower()) && std::isfinite(exact.upper()));
    const double slack = 2 * (exact.upper() - exact.lower()) + 16 * ulp(exact);
    FUZZ_CHECK(exact.lower() - slack <= g && g <= exact.upper() + slack);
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
      check_point(d, e, v, random_point(d, b, rng));
    Point lo(d.size()), hi(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
      lo[i] = b[i].lo;
      hi[i] = d[i].circular ? wrap(d[i], b[i].hi) : b[i].hi;
    }
    check_point(d, e, v, lo);
    check_point(d, e, v, hi);
    check_point(d, e, v, midpoint(d, b));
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
