#include "intervote/geometry/interval.hpp"

#include <algorithm>
#include <cmath>

#include "intervote/detail/small_vector.hpp"

#include "format.hpp"
#include "intervote/error.hpp"

namespace intervote {

namespace {

std::string outside_message(const Component& c) {
  return "outside the domain [" + format_number(c.min) + ", " + format_number(c.max) + "] of '" +
         c.name + "'";
}

// Circular operations compute on an unrolled line, where an arc is an ordinary interval, but
// each bound keeps the stored value it came from and the period it was moved by: results are
// written with those values, never with a shifted one, so no rounding enters a bound.
// Intersection and difference compare the shifted values, which round monotonically: they can
// only see two bounds less than an ulp of the period apart as touching. The hull, which must
// hold every part, compares exactly (`past`).
struct Bound {
  double u;    // coordinate on the unrolled line: x + period * P, rounded
  double x;    // the stored value it stands for
  int period;  // whole periods x was moved up by
};
struct Span {
  Bound lo, hi;  // lo.u <= hi.u
};

// v on the unrolled line, k periods up.
Span unroll(const Component& c, const Interval& v, int k) {
  const double p = c.width(), shift = k * p;
  // One rounding per bound: the end of an arc through the seam unrolled one period down is
  // its stored value exactly, so a point there meets it ((hi + p) - p may round off hi).
  const bool through_seam = v.lo > v.hi;
  const double hi = through_seam ? v.hi + (shift + p) : v.hi + shift;
  return {{v.lo + shift, v.lo, k}, {hi, v.hi, through_seam ? k + 1 : k}};
}

// Whether a lies past b on the unrolled line, exactly. Comparing u instead would see an end a
// hair past the seam (10 + 1e-226 rounds to 10 on [0, 10)) on the seam itself, and a hull
// that ends there would leave the hair out.
bool past(const Component& c, const Bound& a, const Bound& b) {
  if (a.period == b.period) return a.x > b.x;
  // Stored values lie in [min, max]: one period up, only min is not past max below it.
  if (a.period == b.period + 1) return !(a.x == c.min && b.x == c.max);
  return a.period > b.period;
}

// b one period up.
Bound up(const Component& c, const Bound& b) {
  return {b.u + c.width(), b.x, b.period + 1};
}

// The stored arc from lo to hi (hi not before lo): a point, the whole circle, or an arc with hi
// written as max rather than min; told apart on u, or `exactly` (the hull).
Interval stored(const Component& c, const Bound& lo, const Bound& hi, bool exactly = false) {
  const double l = lo.x == c.max ? c.min : lo.x;
  if (exactly ? !past(c, hi, lo) : lo.u == hi.u) return {l, l};
  if (exactly ? !past(c, up(c, lo), hi) : hi.u - lo.u >= c.width()) return whole(c);
  return {l, hi.x == c.min ? c.max : hi.x};
}

const Bound& lower_max(const Bound& a, const Bound& b) {
  return a.u >= b.u ? a : b;
}
const Bound& upper_min(const Bound& a, const Bound& b) {
  return a.u <= b.u ? a : b;
}

bool is_whole(const Component& c, const Interval& v) {
  return v.lo == c.min && v.hi == c.max;
}

}  // namespace

Interval whole(const Component& c) {
  return {c.min, c.max};
}

double width(const Component& c, const Interval& v) {
  if (!c.circular || v.lo <= v.hi) return v.hi - v.lo;
  return v.hi - v.lo + c.width();
}

double wrap(const Component& c, double x) {
  if (!c.circular) return x;
  if (c.min <= x && x < c.max) return x;  // the usual case: already on the circle
  const double p = c.width();
  double t = std::fmod(x - c.min, p);
  if (t < 0) t += p;
  if (t >= p) t = 0;  // a tiny negative remainder plus p can round up to p
  return c.min + t;
}

Interval make_interval(const Component& c, double a, double b, bool within_domain,
                       const std::string& field) {
  if (!std::isfinite(a) || !std::isfinite(b))
    throw InputError(field, "bounds must be finite numbers");
  if (!c.circular && a > b) throw InputError(field, "lo > hi on a linear component");
  if (within_domain && (a < c.min || a > c.max || b < c.min || b > c.max))
    throw InputError(field, outside_message(c));
  if (!c.circular) return {a, b};
  if (a <= b && b - a >= c.width()) return whole(c);
  const double lo = wrap(c, a), hi = wrap(c, b);
  if (lo == hi) return {lo, lo};
  return {lo, hi == c.min ? c.max : hi};
}

double distance(const Component& c, double a, double b) {
  double d = std::fabs(a - b);
  if (!c.circular) return d;
  const double p = c.width();
  if (d > p) d = std::fmod(d, p);  // values on the circle differ by at most p
  return std::min(d, p - d);
}

bool contains(const Component& c, const Interval& v, double x) {
  if (!c.circular) return v.lo <= x && x <= v.hi;
  const double t = wrap(c, x);
  if (v.lo <= v.hi) return (v.lo <= t && t <= v.hi) || (t == c.min && v.hi == c.max);
  return t >= v.lo || t <= v.hi;
}

double midpoint(const Component& c, const Interval& v) {
  if (!c.circular) return v.lo + (v.hi - v.lo) / 2;
  return wrap(c, v.lo + width(c, v) / 2);
}

double nearest(const Component& c, const Interval& v, double x) {
  if (!c.circular) return std::clamp(x, v.lo, v.hi);
  if (contains(c, v, x)) return wrap(c, x);
  const double hi = wrap(c, v.hi);
  return distance(c, x, v.lo) <= distance(c, x, hi) ? v.lo : hi;
}

bool intersects(const Component& c, const Interval& a, const Interval& b) {
  if (!c.circular) return a.lo <= b.hi && b.lo <= a.hi;
  return contains(c, a, b.lo) || contains(c, b, a.lo);
}

void intersection(const Component& c, const Interval& a, const Interval& v, IntervalList& out) {
  if (!c.circular) {
    const double lo = std::max(a.lo, v.lo), hi = std::min(a.hi, v.hi);
    if (lo <= hi) out.push_back({lo, hi});
    return;
  }
  if (is_whole(c, v)) {
    out.push_back(a);
    return;
  }
  if (is_whole(c, a)) {
    out.push_back(v);
    return;
  }
  // Both arcs shorter than the period: meet a with v's copies one period apart.
  const Span s = unroll(c, a, 0);
  for (int k = -1; k <= 1; ++k) {
    const Span t = unroll(c, v, k);
    const Bound& lo = lower_max(s.lo, t.lo);
    const Bound& hi = upper_min(s.hi, t.hi);
    if (lo.u <= hi.u) out.push_back(stored(c, lo, hi));
  }
}

void difference(const Component& c, const Interval& a, const Interval& v, IntervalList& outside,
                IntervalList& inside) {
  // Closure: a forbidden point inside a non-degenerate interval removes nothing.
  if (v.degenerate() && !a.degenerate()) {
    outside.push_back(a);
    return;
  }
  intersection(c, a, v, inside);
  if (inside.empty()) {
    outside.push_back(a);
    return;
  }
  if (!c.circular) {
    if (a.lo < v.lo) outside.push_back({a.lo, v.lo});
    if (a.hi > v.hi) outside.push_back({v.hi, a.hi});
    return;
  }
  if (is_whole(c, v)) return;
  if (is_whole(c, a)) {
    // The whole circle minus an arc is the complementary arc (one piece, through the seam).
    const Span t = unroll(c, v, 0);
    outside.push_back(stored(c, t.hi, up(c, t.lo)));
    return;
  }
  // Subtract v's copies one period apart from a on the unrolled line.
  boost::container::static_vector<Span, 4> parts{unroll(c, a, 0)}, next;
  for (int k = -1; k <= 1; ++k) {
    const Span t = unroll(c, v, k);
    next.clear();
    for (const Span& s : parts) {
      if (t.hi.u < s.lo.u || t.lo.u > s.hi.u) {
        next.push_back(s);
        continue;
      }
      if (s.lo.u < t.lo.u) next.push_back({s.lo, t.lo});
      if (s.hi.u > t.hi.u) next.push_back({t.hi, s.hi});
    }
    parts = next;
  }
  for (const Span& s : parts)
    outside.push_back(stored(c, s.lo, s.hi));
}

Interval hull(const Component& c, std::span<const Interval> parts) {
  if (parts.empty()) return {c.min, c.min};
  if (parts.size() == 1) return parts.front();
  if (!c.circular) {
    Interval h = parts.front();
    for (const Interval& s : parts)
      h = {std::min(h.lo, s.lo), std::max(h.hi, s.hi)};
    return h;
  }
  const double p = c.width();
  boost::container::small_vector<Span, 32> arcs;
  for (const Interval& s : parts) {
    if (is_whole(c, s)) return whole(c);
    arcs.push_back(unroll(c, s, 0));
  }
  std::sort(arcs.begin(), arcs.end(), [&](const Span& x, const Span& y) {
    return past(c, y.lo, x.lo) || (!past(c, x.lo, y.lo) && past(c, y.hi, x.hi));
  });
  // Merge overlapping arcs on the unrolled line starting at the first lo.
  boost::container::small_vector<Span, 32> merged;
  for (const Span& s : arcs) {
    if (!merged.empty() && !past(c, s.lo, merged.back().hi)) {
      if (past(c, s.hi, merged.back().hi)) merged.back().hi = s.hi;
    } else {
      merged.push_back(s);
    }
  }
  // The last merged arc may wrap onto the first ones.
  while (merged.size() > 1 && !past(c, up(c, merged.front().lo), merged.back().hi)) {
    const Bound first_hi = up(c, merged.front().hi);
    if (past(c, first_hi, merged.back().hi)) merged.back().hi = first_hi;
    merged.erase(merged.begin());
  }
  if (merged.size() == 1) return stored(c, merged.front().lo, merged.front().hi, true);
  // The largest gap between consecutive arcs (cyclically) is left out of the hull; among equal
  // gaps the one that starts first on the unrolled line.
  std::size_t best = 0;
  double best_gap = -1;
  for (std::size_t i = 0; i < merged.size(); ++i) {
    const double next_lo = i + 1 < merged.size() ? merged[i + 1].lo.u : merged.front().lo.u + p;
    const double gap = next_lo - merged[i].hi.u;
    if (gap > best_gap) {
      best_gap = gap;
      best = i;
    }
  }
  if (best_gap <= 0) return whole(c);
  const Span& first = merged[(best + 1) % merged.size()];
  const Span& last = merged[best];
  // From the arc after the gap all the way round to the arc before it (a period up, unless the
  // gap is the one back to the first arc).
  const int turn = best + 1 < merged.size() ? 1 : 0;
  return stored(c, first.lo, {first.lo.u + p - best_gap, last.hi.x, last.hi.period + turn}, true);
}

}  // namespace intervote
