// The box algebra (box.hpp, box_restriction.hpp, box_region.hpp) under keep/forbid restrictions.
//
// Input: a domain of 1 to 3 components (linear or circular, integer bounds), a proposal box and
// up to 6 keep/forbid boxes, every bound on a grid of quarters, so the checks below compute
// exactly. Invariants, checked here by an independent route: the pieces are valid boxes of the
// domain, inside the proposal, pairwise disjoint (relative interiors), no piece's interior meets
// a forbidden box; and at sampled points off the grid, membership of the pieces (and of the
// region's contains()) is what the restrictions say: x in A, in every kept box, in no forbidden
// one. On a component where the proposal is one value, "in" is closed membership there (the
// closure is taken within the proposal's own affine hull).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fuzz_support.hpp"
#include "intervote/error.hpp"
#include "intervote/geometry/box.hpp"
#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/box_restriction.hpp"

namespace {

using namespace intervote;
using fuzz::Bytes;

// An interval unwrapped: [lo, hi] with hi = hi + P for an arc through the seam.
struct Span {
  double lo = 0.0;
  double hi = 0.0;
};

Span unwrap(const Component& c, const Interval& v) {
  if (c.circular && v.lo > v.hi) return {v.lo, v.hi + c.width()};
  return {v.lo, v.hi};
}

// The shifts by whole periods under which two spans on a circle can meet.
std::vector<double> shifts(const Component& c) {
  if (!c.circular) return {0.0};
  return {-c.width(), 0.0, c.width()};
}

bool meets_closed(const Component& c, const Interval& v, double x) {
  const Span s = unwrap(c, v);
  for (double k : shifts(c))
    if (s.lo <= x + k && x + k <= s.hi) return true;
  return false;
}

bool meets_open(const Component& c, const Interval& v, double x) {
  const Span s = unwrap(c, v);
  for (double k : shifts(c))
    if (s.lo < x + k && x + k < s.hi) return true;
  return false;
}

// Whether the relative interiors of a and b meet on component c: overlap of positive length, a
// point strictly inside a wider interval, or the same point.
bool interiors_meet(const Component& c, const Interval& a, const Interval& b) {
  if (a.degenerate() && b.degenerate()) return meets_closed(c, b, a.lo);
  if (a.degenerate()) return meets_open(c, b, a.lo);
  if (b.degenerate()) return meets_open(c, a, b.lo);
  const Span s = unwrap(c, a), t = unwrap(c, b);
  for (double k : shifts(c))
    if (std::min(s.hi, t.hi + k) - std::max(s.lo, t.lo + k) > 0) return true;
  return false;
}

// Whether a piece's interval p meets the interior of a forbidden interval r (a degenerate r has
// none; a sliver p meets it when strictly inside).
bool meets_interior(const Component& c, const Interval& p, const Interval& r) {
  if (r.degenerate()) return false;
  return p.degenerate() ? meets_open(c, r, p.lo) : interiors_meet(c, p, r);
}

bool arc_inside(const Component& c, const Interval& inner, const Interval& outer) {
  if (c.circular && outer == whole(c)) return true;
  const Span s = unwrap(c, inner), t = unwrap(c, outer);
  for (double k : shifts(c))
    if (t.lo <= s.lo + k && s.hi + k <= t.hi) return true;
  return false;
}

// A value of the quarter grid in [lo, hi].
double quarter(Bytes& in, double lo, double hi) {
  const auto steps = static_cast<unsigned>((hi - lo) * 4);
  return lo + in.below(steps + 1) / 4.0;
}

struct Case {
  std::shared_ptr<const Domain> domain;
  Box proposal;
  std::vector<std::shared_ptr<BoxRestriction>> restrictions;
};

Case decode(Bytes& in) {
  Case k;
  std::vector<Component> cs;
  const unsigned n = 1 + in.below(3);
  for (unsigned i = 0; i < n; ++i) {
    Component c;
    c.name = "c" + std::to_string(i);
    c.circular = in.flag();
    c.min = static_cast<double>(in.below(64)) - 32;
    c.max = c.min + 1 + in.below(32);
    cs.push_back(c);
  }
  k.domain = std::make_shared<const Domain>(cs);
  const Domain& d = *k.domain;
  for (std::size_t i = 0; i < d.size(); ++i) {
    double a = quarter(in, d[i].min, d[i].max), b = quarter(in, d[i].min, d[i].max);
    if (!d[i].circular && a > b) std::swap(a, b);
    if (d[i].circular && a == d[i].max) a = d[i].min;  // an arc starts in [min, max)
    if (in.below(4) == 0) a = b;                       // often one value
    k.proposal.push_back(make_interval(d[i], a, b, /*within_domain=*/true, "proposal"));
  }
  const unsigned m = in.below(7);
  for (unsigned r = 0; r < m; ++r) {
    const auto mode = in.flag() ? BoxRestriction::Mode::keep : BoxRestriction::Mode::forbid;
    std::vector<std::pair<std::string, Interval>> bounds;
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (in.below(4) == 0) continue;  // unnamed: the whole component
      const double reach = d[i].width() / 2;
      double a = quarter(in, d[i].min - reach, d[i].max + reach);
      double b = quarter(in, d[i].min - reach, d[i].max + reach);
      if (!d[i].circular && a > b) std::swap(a, b);
      if (in.below(4) == 0) b = a;
      bounds.emplace_back(d[i].name, Interval{a, b});
    }
    k.restrictions.push_back(BoxRestriction::from_bounds(k.domain, bounds, mode));
  }
  return k;
}

// x in cl(A ∩ F_1 ∩ ...) for a point off the quarter grid on A's non-degenerate components.
bool expected(const Case& k, const Point& x) {
  const Domain& d = *k.domain;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!meets_closed(d[i], k.proposal[i], x[i])) return false;
  for (const auto& r : k.restrictions) {
    bool in_box = true;
    for (std::size_t i = 0; i < d.size(); ++i)
      in_box = in_box && meets_closed(d[i], r->box()[i], x[i]);
    if (in_box != (r->mode() == BoxRestriction::Mode::keep)) return false;
  }
  return true;
}

// With INTERVOTE_FUZZ_VERBOSE set: the decoded case and its pieces, to read a finding.
void describe(const Case& k, const BoxList& pieces) {
  if (!fuzz::verbose()) return;
  const Domain& d = *k.domain;
  auto box = [&](const Box& b) {
    for (std::size_t i = 0; i < d.size(); ++i)
      std::fprintf(stderr, " [%g, %g]", b[i].lo, b[i].hi);
    std::fprintf(stderr, "\n");
  };
  for (std::size_t i = 0; i < d.size(); ++i)
    std::fprintf(stderr, "%s [%g, %g]%s\n", d[i].name.c_str(), d[i].min, d[i].max,
                 d[i].circular ? " circular" : "");
  std::fprintf(stderr, "proposal");
  box(k.proposal);
  for (const auto& r : k.restrictions) {
    std::fprintf(stderr, "%s", r->mode() == BoxRestriction::Mode::keep ? "keep" : "forbid");
    box(r->box());
  }
  for (const Box& p : pieces) {
    std::fprintf(stderr, "piece");
    box(p);
  }
}

void check(const Case& k) {
  const Domain& d = *k.domain;
  RegionPtr region = std::make_shared<BoxRegion>(k.domain, k.proposal);
  for (const auto& r : k.restrictions)
    region = r->apply(region);
  const auto* boxes = dynamic_cast<const BoxRegion*>(region.get());
  FUZZ_CHECK(boxes != nullptr);
  const BoxList& pieces = boxes->boxes();
  describe(k, pieces);

  for (const Box& p : pieces) {
    FUZZ_CHECK(valid_box(d, p, /*within_domain=*/true));
    for (std::size_t i = 0; i < d.size(); ++i)
      FUZZ_CHECK(arc_inside(d[i], p[i], k.proposal[i]));
    for (const auto& r : k.restrictions) {
      if (r->mode() != BoxRestriction::Mode::forbid) continue;
      // Within A's affine hull: on a component where A is one value, R's closed interval counts.
      bool meets = true;
      for (std::size_t i = 0; i < d.size() && meets; ++i)
        meets = k.proposal[i].degenerate() ? meets_closed(d[i], r->box()[i], p[i].lo)
                                           : meets_interior(d[i], p[i], r->box()[i]);
      FUZZ_CHECK(!meets);
    }
  }
  for (std::size_t a = 0; a < pieces.size(); ++a)
    for (std::size_t b = a + 1; b < pieces.size(); ++b) {
      bool meets = true;
      for (std::size_t i = 0; i < d.size() && meets; ++i)
        meets = interiors_meet(d[i], pieces[a][i], pieces[b][i]);
      FUZZ_CHECK(!meets);
    }

  // Sampled points of A, at odd multiples of 1/8 on its non-degenerate components.
  Rng rng(pieces.size() * 7919 + k.restrictions.size());
  for (int s = 0; s < 200; ++s) {
    Point x(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
      const Span a = unwrap(d[i], k.proposal[i]);
      const auto eighths = static_cast<std::uint64_t>((a.hi - a.lo) * 4);
      if (eighths == 0) {
        x[i] = a.lo;
        continue;
      }
      const double v = a.lo + (2.0 * static_cast<double>(rng.index(eighths)) + 1) / 8;
      x[i] = wrap(d[i], v);
    }
    bool in_pieces = false;
    for (const Box& p : pieces)
      in_pieces = in_pieces || contains(d, p, x);
    FUZZ_CHECK(in_pieces == expected(k, x));
    FUZZ_CHECK(region->contains(x) == in_pieces);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 256) return 0;
  Bytes in(data, size);
  std::optional<Case> k;
  try {
    k = decode(in);
  } catch (const InputError&) {
    return 0;  // bounds the decoder does not rule out (e.g. an arc starting at max)
  }
  check(*k);
  return 0;
}
