// The contractors and separators of intervote::nlopt (contract.cpp, PredicateRestriction's
// separate(), the paving they drive) against point evaluation.
//
// Input: a formula's text over the domain of fuzz_expression (x in [-4, 4], y in [0, 10], a
// circular h in [0, 360)). A formula that does not compile must be refused with InputError; a
// numeric one is contracted once (it contracts nothing). A predicate is taken over a few boxes
// (the whole domain, an arc through the seam, a box with a degenerate side, random boxes) and,
// at sampled points of each, certified by the point's own enclosure (the box of that one point):
// upper bound <= 0 and defined, the predicate holds there in real arithmetic; lower bound > 0
// and defined, its negation holds; for a restriction, lower bound > 0 or undefined everywhere,
// the point is not admitted. Other points (an enclosure across 0: within rounding of the
// boundary; or maybe undefined where that matters) are not judged. Then:
//   - contract(), contract_parts() and contract_union(), on both sides, keep every point where
//     their side certainly holds, in boxes valid and inside the box;
//   - separate() of the keep and the forbid restriction: the outer part holds every certainly
//     admitted point, the inner part every certainly refused one;
//   - the keep restriction applied to the box (a paving): the region holds a certainly admitted
//     point, and a point it holds is admitted (both unless admits(), in double, disagrees with
//     the point's enclosure: within rounding of the boundary); each piece's hull holds the
//     piece's admitted points.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "expression_tree.hpp"
#include "formula_fuzz_support.hpp"
#include "fuzz_support.hpp"
#include "intervote/error.hpp"
#include "intervote/geometry/box.hpp"
#include "intervote/nlopt/expression.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"

namespace {

using namespace intervote;
using fuzz::hash;
using fuzz::random_box;
using fuzz::random_point;
using nlopt::Enclosure;
using nlopt::PredicateRestriction;
using nlopt::detail::Side;
using Mode = PredicateRestriction::Mode;

const std::shared_ptr<const Domain>& domain_ptr() {
  static const auto d = std::make_shared<const Domain>(fuzz::formula_domain());
  return d;
}

// The whole domain but one component, a single value there (an end, the seam, or inside).
Box degenerate_box(const Domain& d, Rng& rng) {
  Box b = whole(d);
  const std::size_t i = rng.index(d.size());
  const Component& c = d[i];
  const double v = std::array{c.min, c.max, rng.uniform(c.min, c.max)}[rng.index(3)];
  const double at = c.circular ? wrap(c, v) : v;  // on the circle max is the seam, min
  b[i] = {at, at};
  return b;
}

// 40 points of b: its corners, its midpoint and random points (on a circle along the arc,
// wrapped onto [min, max)).
std::vector<Point> sample(const Domain& d, const Box& b, Rng& rng) {
  std::vector<Point> points;
  const std::size_t n = d.size();
  for (std::size_t corner = 0; corner < (std::size_t{1} << n); ++corner) {
    Point x(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double v = (corner >> i) & 1 ? b[i].hi : b[i].lo;
      x[i] = d[i].circular ? wrap(d[i], v) : v;
    }
    points.push_back(std::move(x));
  }
  points.push_back(midpoint(d, b));
  while (points.size() < 40)
    points.push_back(random_point(d, b, rng));
  return points;
}

// Up to n points of b on or just past a face of one of `kept` (by an ulp up to 2^-8 of the
// component): where a contraction that cut too deep would lose a point.
std::vector<Point> near_faces(const Domain& d, const Box& b, std::span<const Box> kept, Rng& rng,
                              int n) {
  std::vector<Point> points;
  for (int k = 0; k < n && !kept.empty(); ++k) {
    const Box& p = kept[rng.index(kept.size())];
    Point x = random_point(d, p, rng);
    const std::size_t i = rng.index(d.size());
    const Component& c = d[i];
    const bool low = rng.index(2) == 0;
    const double end = low ? p[i].lo : p[i].hi;
    // On the face, an ulp past it, or 2^-40, 2^-20, 2^-8 of the component past it.
    const std::size_t step = rng.index(5);
    double v = end;
    if (step == 1) v = std::nextafter(end, low ? -HUGE_VAL : HUGE_VAL);
    if (step >= 2) v += (low ? -1 : 1) * std::ldexp(c.width(), std::array{-40, -20, -8}[step - 2]);
    x[i] = c.circular ? wrap(c, v) : v;
    if (contains(c, b[i], x[i])) points.push_back(std::move(x));
  }
  return points;
}

Box point_box(const Point& x) {
  Box at;
  for (double v : x)
    at.push_back({v, v});
  return at;
}

// ---- Printing, to read a finding (always on the way to a broken check; with
// INTERVOTE_FUZZ_VERBOSE for every case).

void print_box(const char* name, const Box& b) {
  std::fprintf(stderr, "%s", name);
  for (const Interval& v : b)
    std::fprintf(stderr, " [%.17g, %.17g]", v.lo, v.hi);
  std::fprintf(stderr, "\n");
}

void print_list(const char* name, const BoxList& boxes) {
  std::fprintf(stderr, "%s: %zu boxes\n", name, boxes.size());
  for (const Box& b : boxes)
    print_box("   ", b);
}

void print_point(const char* what, const Point& x, const Enclosure& e) {
  std::fprintf(stderr, "%s (%.17g, %.17g, %.17g): enclosure [%.17g, %.17g]%s\n", what, x[0], x[1],
               x[2], e.lower(), e.upper(), e.maybe_undefined() ? " maybe undefined" : "");
}

// ---- Certification at a point, from the point's own enclosure (outward rounded, so it holds
// the exact value; the double value may round across 0 and is never used for it).

// Whether every comparison of t is defined at the point box `at`. On the boundary (g = 0) Kleene's
// || may settle on one side while the other is undefined (x < 0/0 || y >= y is 0 everywhere):
// there the g <= 0 form holds and, negated, forbids nothing, while the contractors read the
// negation as undefined and remove the point. Such a point is the boundary's, not judged.
bool atoms_defined(const nlopt::detail::Tree& t, const Box& at) {
  std::vector<Enclosure> v(t.nodes.size());
  for (std::size_t i = 0; i < t.nodes.size(); ++i) {
    const nlopt::detail::Node& n = t.nodes[i];
    v[i] = n.op == nlopt::detail::TreeOp::variable
               ? Enclosure(at[n.var].lo, at[n.var].hi)
               : nlopt::detail::forward(n, v[n.left], v[n.right]);
    if (nlopt::detail::is_comparison(n.op) && (v[i].empty() || v[i].maybe_undefined()))
      return false;
  }
  return true;
}

// The predicate (or the restriction, g with its mode folded in) certainly holds at the point
// box `at`: g <= 0 there and defined, and off the boundary or with every atom defined.
bool certainly_holds(const Enclosure& e, const nlopt::detail::Tree& t, const Box& at) {
  return !e.empty() && !e.maybe_undefined() &&
         (e.upper() < 0 || (e.upper() == 0 && atoms_defined(t, at)));
}
bool certainly_fails(const Enclosure& e) {
  return !e.empty() && !e.maybe_undefined() && e.lower() > 0;
}
// Not admitted: g > 0 or undefined at the point, whichever it is.
bool certainly_refused(const Enclosure& e) {
  return e.empty() || e.lower() > 0;
}

// Every box of a contraction or separation valid and inside b.
void check_parts(const Domain& d, const Box& b, const BoxList& parts, const char* what) {
  for (const Box& p : parts) {
    const bool ok = valid_box(d, p, /*within_domain=*/true) && inside(d, p, b);
    if (!ok || fuzz::verbose()) {
      std::fprintf(stderr, "%s:\n", what);
      print_box("  box", b);
      print_box("  part", p);
    }
    FUZZ_CHECK(valid_box(d, p, /*within_domain=*/true));
    FUZZ_CHECK(inside(d, p, b));
  }
}

// x, certified on the kept side, lies in a kept box.
void check_kept(const Domain& d, const BoxList& kept, const Point& x, const Enclosure& e,
                const char* what) {
  const bool ok = contains(d, as_span(kept), x);
  if (!ok) {
    print_point(what, x, e);
    print_list("  kept", kept);
  }
  FUZZ_CHECK(ok);
}

// The plain contractors over b, on both sides.
void check_contractors(const nlopt::Expression& e, const Box& b, const std::vector<Point>& sampled,
                       Rng& rng) {
  const Domain& d = *domain_ptr();
  const nlopt::detail::Tree& t = e.tree();
  for (Side side : {Side::set, Side::complement}) {
    const bool set = side == Side::set;
    Box one = b;
    BoxList contracted;
    if (nlopt::detail::contract(t, one, side)) contracted.push_back(one);
    BoxList parts, unions;
    const bool parts_left = nlopt::detail::contract_parts(t, b, side, parts);
    const bool union_left = nlopt::detail::contract_union(t, b, side, unions);
    if (fuzz::verbose()) {
      std::fprintf(stderr, "%s, %s side\n", e.text().c_str(), set ? "set" : "complement");
      print_box("  box", b);
      print_list("  contract", contracted);
      print_list("  contract_parts", parts);
      print_list("  contract_union", unions);
    }
    FUZZ_CHECK(parts_left == !parts.empty());
    FUZZ_CHECK(union_left == !unions.empty());
    check_parts(d, b, contracted, "contract");
    check_parts(d, b, parts, "contract_parts");
    check_parts(d, b, unions, "contract_union");
    std::vector<Point> points = sampled;
    for (const BoxList* kept : {&contracted, &unions})
      for (Point& x : near_faces(d, b, as_span(*kept), rng, 4))
        points.push_back(std::move(x));
    for (const Point& x : points) {
      const Box at = point_box(x);
      const Enclosure g = e.enclose(at);
      if (!(set ? certainly_holds(g, t, at) : certainly_fails(g))) continue;
      const char* what = set ? "predicate holds at" : "predicate fails at";
      check_kept(d, contracted, x, g, what);
      check_kept(d, parts, x, g, what);
      check_kept(d, unions, x, g, what);
    }
  }
}

// The restriction's separator over b.
void check_separator(const PredicateRestriction& r, const Box& b, const std::vector<Point>& sampled,
                     Rng& rng) {
  const Domain& d = r.domain();
  BoxList outer, inner;
  r.separate(b, outer, inner);
  const bool keep = r.mode() == Mode::keep;
  if (fuzz::verbose()) {
    std::fprintf(stderr, "%s %s: separate\n", keep ? "keep" : "forbid", r.description().c_str());
    print_box("  box", b);
    print_list("  outer", outer);
    print_list("  inner", inner);
  }
  check_parts(d, b, outer, "outer");
  check_parts(d, b, inner, "inner");
  std::vector<Point> points = sampled;
  for (const BoxList* side : {&outer, &inner})
    for (Point& x : near_faces(d, b, as_span(*side), rng, 4))
      points.push_back(std::move(x));
  for (const Point& x : points) {
    const Box at = point_box(x);
    const Enclosure g = r.g(at);  // the mode folded in
    if (certainly_holds(g, r.expression()->tree(), at))
      check_kept(d, outer, x, g, keep ? "keep: admitted point" : "forbid: admitted point");
    else if (certainly_refused(g))
      check_kept(d, inner, x, g, keep ? "keep: refused point" : "forbid: refused point");
  }
}

// The paving of b under the keep restriction.
void check_paving(const std::shared_ptr<const PredicateRestriction>& r, const Box& b,
                  const std::vector<Point>& sampled, Rng& rng) {
  const Domain& d = r->domain();
  const RegionPtr region = r->apply(std::make_shared<BoxRegion>(domain_ptr(), b));
  const RegionList pieces = region->pieces();
  if (fuzz::verbose()) {
    std::fprintf(stderr, "keep %s: %s region of %zu cells, %zu pieces\n", r->description().c_str(),
                 std::string(region->kind()).c_str(), region->size(), pieces.size());
    print_box("  box", b);
  }
  std::vector<Point> points = sampled;
  std::vector<Box> cells;
  for (const RegionPtr& cell : region->cells())
    cells.push_back(cell->hull());
  for (Point& x : near_faces(d, b, cells, rng, 8))
    points.push_back(std::move(x));
  for (const Point& x : points) {
    const Box at = point_box(x);
    const Enclosure g = r->g(at);
    const bool admitted = r->admits(x);
    const bool in = region->contains(x);
    // Where the double evaluation rounds across 0 (admits() disagrees with the point's
    // enclosure) the point is the boundary's: not judged.
    const bool certain = certainly_holds(g, r->expression()->tree(), at);
    const bool lost = certain && admitted && !in;
    const bool refused = in && !admitted && certainly_refused(g);
    if (lost || refused) {
      print_point(lost ? "admitted but not contained:" : "contained but refused:", x, g);
      print_box("  box", b);
    }
    FUZZ_CHECK(!lost);
    FUZZ_CHECK(!refused);
    // Hulls bound the exact set (a paving's end on contracted, outward-rounded bounds), while
    // contains() rounds to double: only a certified point is judged.
    if (!certain || !in) continue;
    for (const RegionPtr& piece : pieces)
      if (piece->contains(x)) {
        const Box h = piece->hull();
        if (!contains(d, h, x)) {
          print_point("a piece's point outside its hull:", x, g);
          print_box("  hull", h);
        }
        FUZZ_CHECK(contains(d, h, x));
      }
  }
}

void check(const nlopt::Expression& e, std::uint64_t seed) {
  const Domain& d = *domain_ptr();
  Rng rng(seed);
  const std::shared_ptr<const PredicateRestriction> keep =
      PredicateRestriction::from_expression(domain_ptr(), e, Mode::keep);
  const std::shared_ptr<const PredicateRestriction> forbid =
      PredicateRestriction::from_expression(domain_ptr(), e, Mode::forbid);
  std::vector<Box> boxes{whole(d), Box{whole(d[0]), whole(d[1]), {350, 10}},
                         degenerate_box(d, rng)};
  for (int k = 0; k < 3; ++k)
    boxes.push_back(random_box(d, rng));
  // A paving of a wide box costs up to its cell budget (2048): one of the three wide boxes is
  // paved, and the random ones.
  const std::size_t paved = seed % 3;
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const Box& b = boxes[k];
    FUZZ_CHECK(valid_box(d, b, /*within_domain=*/true));
    const std::vector<Point> points = sample(d, b, rng);
    check_contractors(e, b, points, rng);
    check_separator(*keep, b, points, rng);
    check_separator(*forbid, b, points, rng);
    if (k == paved || k >= 3) check_paving(keep, b, points, rng);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 512) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::optional<nlopt::Expression> e;
  try {
    e.emplace(*domain_ptr(), text, "where");
  } catch (const InputError&) {
    return 0;  // a refused formula: the contract for bad input
  }
  if (!e->is_predicate()) {
    // A number contracts nothing (and must not crash trying).
    Box b = whole(*domain_ptr());
    FUZZ_CHECK(nlopt::detail::contract(e->tree(), b, Side::set));
    FUZZ_CHECK(b == whole(*domain_ptr()));
    return 0;
  }
  check(*e, hash(text));
  return 0;
}
