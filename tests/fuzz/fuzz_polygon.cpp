// Polygon restrictions (intervote::cgal, polygon_restriction.hpp) applied to a box.
//
// Input: a domain of 2 or 3 components (the plane's may be circular), a box of it, and one or two
// polygons over the same two components (outer ring of 3 to 12 vertices, up to 2 holes), each
// kept or forbidden. Vertices are on a coarse grid (so repeated vertices, collinear edges and
// self-intersections are common) or, now and then, any 8 bytes as a double (NaN, infinities,
// huge and tiny values). A polygon that is refused must be refused with InputError; anything
// else is a finding. For one that is accepted: at points drawn in the box (off its bounds, so
// almost never on an edge; on a box with a single value, a point no restriction classifies as
// boundary), the region holds x exactly when every restriction's own admits() does; each such point
// lies in exactly one of the region's pieces and in its hull; points the region samples lie in it.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fuzz_support.hpp"
#include "intervote/cgal/polygon_restriction.hpp"
#include "intervote/error.hpp"
#include "intervote/geometry/box.hpp"
#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/restriction.hpp"
#include "region_fuzz_support.hpp"

namespace {

using namespace intervote;
using cgal::PolygonRestriction;
using fuzz::Bytes;

struct Case {
  std::shared_ptr<const Domain> domain;
  Box box;
  bool box_has_a_point = false;  // degenerate on some component
  struct Spec {
    PolygonRestriction::Mode mode;
    std::array<std::string, 2> over;
    PolygonRestriction::Ring outer;
    std::vector<PolygonRestriction::Ring> holes;
  };
  std::vector<Spec> specs;  // what the restrictions are made of
  std::vector<std::shared_ptr<const PolygonRestriction>> restrictions;
};

// A coordinate for component c: a grid of 1/16 of its width over [min - W/2, max + W/2], or
// (one time in 16) any double.
double coordinate(Bytes& in, const Component& c) {
  if (in.below(16) == 0) {
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k)
      bits = bits << 8 | in.byte();
    double v = 0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  return c.min - c.width() / 2 + c.width() / 16 * in.below(33);
}

PolygonRestriction::Ring ring(Bytes& in, const Domain& d, const std::array<std::size_t, 2>& over,
                              unsigned most) {
  PolygonRestriction::Ring r(3 + in.below(most - 2));
  for (auto& v : r)
    v = {coordinate(in, d[over[0]]), coordinate(in, d[over[1]])};
  return r;
}

Case decode(Bytes& in) {
  Case k;
  std::vector<Component> cs;
  const unsigned n = 2 + in.below(2);
  for (unsigned i = 0; i < n; ++i) {
    Component c;
    c.name = "c" + std::to_string(i);
    c.circular = in.below(3) == 0;
    c.min = static_cast<double>(in.below(32)) - 16;
    c.max = c.min + 1 + in.below(16);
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
  const std::array<std::size_t, 2> over =
      in.flag() ? std::array<std::size_t, 2>{0, 1} : std::array<std::size_t, 2>{1, 0};
  const std::array<std::string, 2> names{d[over[0]].name, d[over[1]].name};
  const unsigned m = 1 + in.below(2);
  for (unsigned p = 0; p < m; ++p) {
    const auto mode = in.flag() ? PolygonRestriction::Mode::keep : PolygonRestriction::Mode::forbid;
    const PolygonRestriction::Ring outer = ring(in, d, over, 12);
    std::vector<PolygonRestriction::Ring> holes(in.below(3));
    for (auto& h : holes)
      h = ring(in, d, over, 6);
    k.specs.push_back({mode, names, outer, holes});
  }
  return k;
}

// Throws InputError for a refused polygon.
void make_restrictions(Case& k) {
  for (const Case::Spec& s : k.specs)
    k.restrictions.push_back(std::make_shared<PolygonRestriction>(k.domain, s.over, s.outer,
                                                                  s.holes, s.mode, "polygon"));
}

// With INTERVOTE_FUZZ_VERBOSE set: the decoded case, to read a finding.
void describe(const Case& k) {
  if (!fuzz::verbose()) return;
  fuzz::describe_box(*k.domain, k.box);
  auto ring = [](const char* what, const PolygonRestriction::Ring& r) {
    std::fprintf(stderr, "  %s", what);
    for (const auto& v : r)
      std::fprintf(stderr, " (%.17g, %.17g)", v[0], v[1]);
    std::fprintf(stderr, "\n");
  };
  for (const Case::Spec& s : k.specs) {
    std::fprintf(stderr, "%s over (%s, %s)\n",
                 s.mode == PolygonRestriction::Mode::keep ? "keep" : "forbid", s.over[0].c_str(),
                 s.over[1].c_str());
    ring("outer", s.outer);
    for (const auto& h : s.holes)
      ring("hole ", h);
  }
}

void check(const Case& k) {
  const Domain& d = *k.domain;
  RegionPtr region = std::make_shared<BoxRegion>(k.domain, k.box);
  for (const auto& r : k.restrictions)
    region = r->apply(region);
  const RegionList pieces = region->pieces();
  const Box hull = region->empty() ? Box{} : region->hull();
  if (!region->empty()) FUZZ_CHECK(valid_box(d, hull, /*within_domain=*/true));

  Rng rng(k.restrictions.size() * 31 + pieces.size());
  for (int s = 0; s < 64; ++s) {
    const auto x = fuzz::draw(d, k.box, rng);
    if (!x) continue;
    bool admitted = true;
    for (const auto& r : k.restrictions)
      admitted = admitted && r->admits(*x);
    const bool in = region->contains(*x);
    // A box with a single value can meet a forbidden polygon only at its boundary (removed
    // from the region, yet admitted: not in the polygon's interior): such points are skipped.
    if (k.box_has_a_point && !fuzz::off_every_edge(*k.domain, k.restrictions, *x)) continue;
    FUZZ_CHECK(in == admitted);
    std::size_t holders = 0;
    for (const auto& p : pieces)
      holders += p->contains(*x) ? 1 : 0;
    FUZZ_CHECK(holders == (in ? 1u : 0u));
    if (in) FUZZ_CHECK(contains(d, hull, *x));
  }
  for (int s = 0; s < 8; ++s) {
    const auto x = region->sample(rng);
    if (!x) break;
    FUZZ_CHECK(x->size() == d.size());
    FUZZ_CHECK(contains(d, hull, *x));
    FUZZ_CHECK(region->contains(*x));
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
    make_restrictions(k);
  } catch (const InputError&) {
    return 0;  // a refused polygon: the contract for bad input
  }
  check(k);
  return 0;
}
