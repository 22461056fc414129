#include "intervote/interval.hpp"

#include <algorithm>
#include <cmath>

#include "format.hpp"
#include "intervote/error.hpp"

namespace intervote {

namespace {
std::string outside_message(const Component& c) {
  return "outside the domain [" + format_number(c.min) + ", " + format_number(c.max) + "] of '" +
         c.name + "'";
}
}  // namespace

Interval whole(const Component& c) {
  return {c.min, c.max};
}

double wrap(const Component& c, double x) {
  if (!c.circular) return x;
  const double p = c.width();
  double t = std::fmod(x - c.min, p);
  if (t < 0) t += p;
  if (t >= p) t = 0;  // fmod rounding can land on p itself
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
  const double p = c.width();
  if (a <= b && b - a >= p) return whole(c);
  const double lo = wrap(c, a);
  // Width along the circle; bounds past the domain ([-10, 10]) wrap like any others.
  double w = std::fmod(a <= b ? b - a : b - a + p, p);
  if (w < 0) w += p;
  return {lo, lo + w};
}

double hi_on_circle(const Component& c, const Interval& v) {
  if (!c.circular || v.hi <= c.max) return v.hi;
  return v.hi - c.width();
}

double distance(const Component& c, double a, double b) {
  double d = std::fabs(a - b);
  if (!c.circular) return d;
  const double p = c.width();
  d = std::fmod(d, p);
  return std::min(d, p - d);
}

namespace {

// x as a coordinate of v's unrolled line: in [v.lo, v.lo + P).
double unroll(const Component& c, const Interval& v, double x) {
  double t = wrap(c, x);
  if (t < v.lo) t += c.width();
  return t;
}

void push_linear_difference(const Interval& a, const Interval& v, std::vector<Interval>& out) {
  if (v.hi < a.lo || v.lo > a.hi) {
    out.push_back(a);
    return;
  }
  if (a.lo < v.lo) out.push_back({a.lo, v.lo});
  if (a.hi > v.hi) out.push_back({v.hi, a.hi});
}

Interval normalized(const Component& c, Interval v) {
  const double lo = wrap(c, v.lo);
  return {lo, lo + (v.hi - v.lo)};
}

}  // namespace

bool contains(const Component& c, const Interval& v, double x) {
  if (!c.circular) return v.lo <= x && x <= v.hi;
  return unroll(c, v, x) <= v.hi;
}

double midpoint(const Component& c, const Interval& v) {
  return wrap(c, v.lo + (v.hi - v.lo) / 2);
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

void intersection(const Component& c, const Interval& a, const Interval& v,
                  std::vector<Interval>& out) {
  if (!c.circular) {
    const double lo = std::max(a.lo, v.lo), hi = std::min(a.hi, v.hi);
    if (lo <= hi) out.push_back({lo, hi});
    return;
  }
  const double p = c.width();
  if (v.width() >= p) {
    out.push_back(a);
    return;
  }
  if (a.width() >= p) {
    out.push_back(v);
    return;
  }
  // Both arcs shorter than the period: meet a with v's copies one period apart.
  for (int k = -1; k <= 1; ++k) {
    const double lo = std::max(a.lo, v.lo + k * p), hi = std::min(a.hi, v.hi + k * p);
    if (lo <= hi) out.push_back(normalized(c, {lo, hi}));
  }
}

void difference(const Component& c, const Interval& a, const Interval& v,
                std::vector<Interval>& outside, std::vector<Interval>& inside) {
  // Closure: a forbidden point inside a non-degenerate interval removes nothing.
  if (v.degenerate() && !a.degenerate()) {
    outside.push_back(a);
    return;
  }
  if (!c.circular) {
    intersection(c, a, v, inside);
    push_linear_difference(a, v, outside);
    // [a1, p] and [p, a2] would be the closure of one interval: cannot arise here, since a
    // degenerate v inside a non-degenerate a was handled above.
    return;
  }
  const double p = c.width();
  intersection(c, a, v, inside);
  if (inside.empty()) {
    outside.push_back(a);
    return;
  }
  if (v.width() >= p) return;  // v is the whole circle
  if (a.width() >= p) {
    // The whole circle minus an arc is the complementary arc (one piece, through the seam).
    outside.push_back(normalized(c, {v.hi, v.lo + p}));
    return;
  }
  // Subtract v's copies one period apart from the unrolled a.
  std::vector<Interval> parts{a}, next;
  for (int k = -1; k <= 1; ++k) {
    next.clear();
    for (const Interval& s : parts)
      push_linear_difference(s, {v.lo + k * p, v.hi + k * p}, next);
    parts.swap(next);
  }
  for (const Interval& s : parts)
    outside.push_back(normalized(c, s));
}

Interval hull(const Component& c, const std::vector<Interval>& parts) {
  if (parts.empty()) return {c.min, c.min};
  if (!c.circular) {
    Interval h = parts.front();
    for (const Interval& s : parts)
      h = {std::min(h.lo, s.lo), std::max(h.hi, s.hi)};
    return h;
  }
  const double p = c.width();
  std::vector<Interval> arcs(parts);
  for (const Interval& s : arcs)
    if (s.width() >= p) return whole(c);
  std::sort(arcs.begin(), arcs.end(), [](const Interval& x, const Interval& y) {
    return x.lo < y.lo || (x.lo == y.lo && x.hi < y.hi);
  });
  // Merge overlapping arcs on the unrolled line starting at the first lo.
  std::vector<Interval> merged;
  for (const Interval& s : arcs) {
    if (!merged.empty() && s.lo <= merged.back().hi)
      merged.back().hi = std::max(merged.back().hi, s.hi);
    else
      merged.push_back(s);
  }
  // The last merged arc may wrap onto the first ones.
  while (merged.size() > 1 && merged.back().hi >= merged.front().lo + p) {
    merged.back().hi = std::max(merged.back().hi, merged.front().hi + p);
    merged.erase(merged.begin());
  }
  if (merged.back().hi - merged.front().lo >= p && merged.size() == 1) return whole(c);
  // The largest gap between consecutive arcs (cyclically) is left out of the hull; among equal
  // gaps the one that starts first on the unrolled line.
  std::size_t best = 0;
  double best_gap = -1;
  for (std::size_t i = 0; i < merged.size(); ++i) {
    const double next_lo = i + 1 < merged.size() ? merged[i + 1].lo : merged.front().lo + p;
    const double gap = next_lo - merged[i].hi;
    if (gap > best_gap) {
      best_gap = gap;
      best = i;
    }
  }
  if (best_gap <= 0) return whole(c);
  const std::size_t start = (best + 1) % merged.size();
  const double lo = merged[start].lo;
  return normalized(c, {lo, lo + p - best_gap});
}

}  // namespace intervote
