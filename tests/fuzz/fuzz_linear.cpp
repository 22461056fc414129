// Linear restrictions (intervote::linear) applied to a box, and the polytope algebra behind them.
//
// Input: a domain of 2 or 3 components (some circular), a box of it, and one to three
// restrictions kept or forbidden: conjunctions of one to three half-spaces over random components
// (coefficients and bounds on a coarse grid, so parallel, coincident and axis-aligned facets are
// common, or now and then any 8 bytes as a double), or now and then a box. A restriction that is
// refused must be refused with InputError; anything else is a finding. For one that is accepted:
// at points drawn in the box, off every facet (each restriction's classify() of a small box
// around the point is not boundary), the region holds x exactly when every restriction admits
// it; such a point lies in exactly one piece and in the hull; sampled and nearest points lie in
// the region and its hull. And the two exact routes agree: every part over two coupled
// components has the same hull from its polygon (exact signs) as from CGAL's exact linear
// programs, and the same emptiness.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exact_lp.hpp"
#include "fuzz_support.hpp"
#include "intervote/error.hpp"
#include "intervote/geometry/box.hpp"
#include "intervote/linear/linear_restriction.hpp"
#include "intervote/linear/polytope_region.hpp"
#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "polytope_support.hpp"
#include "region_fuzz_support.hpp"

namespace {

using namespace intervote;
using fuzz::Bytes;
using linear::HalfSpace;
using linear::LinearRestriction;

double any_double(Bytes& in) {
  std::uint64_t bits = 0;
  for (int k = 0; k < 8; ++k)
    bits = bits << 8 | in.byte();
  double v = 0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// A coefficient: quarters in [-2, 2], or (one time in 16) any double.
double coefficient(Bytes& in) {
  if (in.below(16) == 0) return any_double(in);
  return (static_cast<double>(in.below(17)) - 8) / 4;
}

struct Case {
  std::shared_ptr<const Domain> domain;
  std::vector<std::string> text;  // what the restrictions are, for describe()
  Box box;
  bool box_has_a_point = false;
  bool has_box_restriction = false;
  std::vector<RestrictionPtr> restrictions;
};

Case decode(Bytes& in) {
  Case k;
  std::vector<Component> cs;
  const unsigned n = 2 + in.below(2);
  for (unsigned i = 0; i < n; ++i) {
    Component c;
    c.name = "c" + std::to_string(i);
    c.circular = in.below(3) == 0;
    c.min = static_cast<double>(in.below(8)) - 4;
    c.max = c.min + 1 + in.below(8);
    cs.push_back(c);
  }
  k.domain = std::make_shared<const Domain>(cs);
  const Domain& d = *k.domain;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    double a = c.min + c.width() / 8 * in.below(9), b = c.min + c.width() / 8 * in.below(9);
    if (!c.circular && a > b) std::swap(a, b);
    if (c.circular && a == c.max) a = c.min;
    if (in.below(8) == 0) b = a;
    k.box.push_back(make_interval(c, a, b, /*within_domain=*/true, "box"));
    k.box_has_a_point = k.box_has_a_point || k.box.back().degenerate();
  }
  const unsigned m = 1 + in.below(3);
  for (unsigned r = 0; r < m; ++r) {
    const auto mode = in.flag() ? RestrictionMode::keep : RestrictionMode::forbid;
    if (in.below(6) == 0) {
      Box b;
      for (const Component& c : d.components()) {
        double lo = c.min + c.width() / 8 * in.below(9), hi = c.min + c.width() / 8 * in.below(9);
        if (!c.circular && lo > hi) std::swap(lo, hi);
        b.push_back(make_interval(c, lo, hi, false, "box"));
      }
      k.restrictions.push_back(std::make_shared<BoxRestriction>(k.domain, b, mode));
      k.has_box_restriction = true;
      std::string t = mode == RestrictionMode::keep ? "keep box" : "forbid box";
      for (const Interval& v : b)
        t += " [" + std::to_string(v.lo) + ", " + std::to_string(v.hi) + "]";
      k.text.push_back(t);
      continue;
    }
    std::vector<HalfSpace> halves(1 + in.below(3));
    for (HalfSpace& h : halves) {
      for (std::size_t i = 0; i < d.size(); ++i)
        if (in.flag()) h.a.emplace_back(d[i].name, coefficient(in));
      // A bound through the domain's grid of eighths (scaled by the coefficients' size).
      h.le = in.below(16) == 0 ? any_double(in) : (static_cast<double>(in.below(33)) - 16) / 4;
    }
    std::string t = mode == RestrictionMode::keep ? "keep" : "forbid";
    for (const HalfSpace& h : halves) {
      t += " {";
      for (const auto& [name, a] : h.a) {
        char buf[64];
        std::snprintf(buf, sizeof buf, " %.17g %s", a, name.c_str());
        t += buf;
      }
      char buf[48];
      std::snprintf(buf, sizeof buf, " <= %.17g }", h.le);
      t += buf;
    }
    k.text.push_back(t);
    k.restrictions.push_back(std::make_shared<LinearRestriction>(k.domain, halves, mode, "linear"));
    // Half-spaces that are a box are that box restriction, Table 1 included.
    if (k.restrictions.back()->as_box()) k.has_box_restriction = true;
  }
  return k;
}

// The part's hull and emptiness by the exact linear programs, against the polygon's.
void check_routes(const Domain& d, const linear::Polytope& p) {
  if (p.over.size() != 2 || p.facets() == 0) return;
  const linear::detail::Program lp = linear::detail::program(p);
  FUZZ_CHECK(lp.feasible() == !linear::empty(d, p));
  if (!lp.feasible()) return;
  const Box h = linear::hull(d, p);
  for (std::size_t j = 0; j < 2; ++j) {
    std::vector<double> c(2, 0.0);
    c[j] = 1;
    const auto lo = lp.optimum(c, false), hi = lp.optimum(c, true);
    FUZZ_CHECK(lo && hi);
    Interval v{linear::detail::bracket(*lo).lo, linear::detail::bracket(*hi).hi};
    const Component& comp = d[p.over[j]];
    if (comp.circular && v.lo == comp.max) v = {comp.min, comp.min};
    FUZZ_CHECK(h[p.over[j]] == v);
  }
}

// With INTERVOTE_FUZZ_VERBOSE set: the decoded case, to read a finding.
void describe(const Case& k) {
  if (!fuzz::verbose()) return;
  fuzz::describe_box(*k.domain, k.box);
  for (const std::string& t : k.text)
    std::fprintf(stderr, "%s\n", t.c_str());
}

void check(const Case& k) {
  const Domain& d = *k.domain;
  RegionPtr region = std::make_shared<BoxRegion>(k.domain, k.box);
  for (const auto& r : k.restrictions)
    region = r->apply(region);
  if (const auto* pr = dynamic_cast<const linear::PolytopeRegion*>(region.get()))
    for (const linear::Polytope& p : pr->parts()) {
      FUZZ_CHECK(!linear::empty(d, p));
      check_routes(d, p);
    }
  const RegionList pieces = region->pieces();
  const Box hull = region->empty() ? Box{} : region->hull();
  if (!region->empty()) FUZZ_CHECK(valid_box(d, hull, /*within_domain=*/true));
  Rng rng(k.restrictions.size() * 31 + pieces.size());
  for (int s = 0; s < 48; ++s) {
    const auto x = fuzz::draw(d, k.box, rng);
    if (!x || !fuzz::off_every_edge(*k.domain, k.restrictions, *x)) continue;
    // Table 1 removes a point lying on a forbidden box's boundary ([3, 3] hit by [3, 5]),
    // which admits() calls boundary: by design (docs/architecture.md), not compared (for box
    // restrictions and for linear ones that are a box).
    if (k.box_has_a_point && k.has_box_restriction) continue;
    bool admitted = true;
    for (const auto& r : k.restrictions)
      admitted = admitted && r->admits(*x);
    const bool in = region->contains(*x);
    if (in != admitted && fuzz::verbose())
      for (std::size_t i = 0; i < d.size(); ++i)
        std::fprintf(stderr, "x[%zu] = %.17g\n", i, (*x)[i]);
    FUZZ_CHECK(in == admitted);
    std::size_t holders = 0;
    for (const auto& p : pieces)
      holders += p->contains(*x) ? 1 : 0;
    FUZZ_CHECK(holders == (in ? 1u : 0u));
    if (in) FUZZ_CHECK(contains(d, hull, *x));
  }
  if (region->empty()) return;
  for (int s = 0; s < 6; ++s) {
    const auto x = region->sample(rng);
    if (!x) break;
    FUZZ_CHECK(contains(d, hull, *x));
    FUZZ_CHECK(region->contains(*x));
  }
  if (const auto y = fuzz::draw(d, whole(d), rng))
    if (const auto near = region->nearest(*y)) {
      FUZZ_CHECK(region->contains(*near));
      FUZZ_CHECK(contains(d, hull, *near));
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 512) return 0;
  Bytes in(data, size);
  Case k;
  try {
    k = decode(in);
    describe(k);
  } catch (const InputError&) {
    return 0;  // a refused restriction: the contract for bad input
  }
  check(k);
  return 0;
}
