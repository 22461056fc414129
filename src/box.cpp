#include "intervote/box.hpp"

#include <cmath>

#include "intervote/error.hpp"

namespace intervote {

void check_box(const Domain& d, const Box& b, bool within_domain, const std::string& field) {
  if (b.size() != d.size())
    throw InputError(field, "has " + std::to_string(b.size()) + " components, the domain " +
                                std::to_string(d.size()));
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    const Interval& v = b[i];
    const std::string f = field + "." + c.name;
    if (!std::isfinite(v.lo) || !std::isfinite(v.hi))
      throw InputError(f, "bounds must be finite numbers");
    if (v.lo > v.hi) throw InputError(f, "lo > hi");
    if (c.circular) {
      if (v.lo < c.min || v.lo >= c.max || v.width() > c.width())
        throw InputError(f, "an arc is stored with lo in [min, max) and width at most the period");
    } else if (within_domain && (v.lo < c.min || v.hi > c.max)) {
      throw InputError(f, "outside the domain of '" + c.name + "'");
    }
  }
}

Box whole(const Domain& d) {
  Box b;
  b.reserve(d.size());
  for (const Component& c : d.components())
    b.push_back(whole(c));
  return b;
}

bool contains(const Domain& d, const Box& b, const Point& x) {
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!contains(d[i], b[i], x[i])) return false;
  return true;
}

bool intersects(const Domain& d, const Box& a, const Box& b) {
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!intersects(d[i], a[i], b[i])) return false;
  return true;
}

double volume(const Box& b) {
  double v = 1;
  for (const Interval& s : b)
    v *= s.width();
  return v;
}

std::size_t dimension(const Box& b) {
  std::size_t n = 0;
  for (const Interval& s : b)
    n += s.degenerate() ? 0 : 1;
  return n;
}

Point midpoint(const Domain& d, const Box& b) {
  Point p(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    p[i] = midpoint(d[i], b[i]);
  return p;
}

Point nearest(const Domain& d, const Box& b, const Point& x) {
  Point p(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    p[i] = nearest(d[i], b[i], x[i]);
  return p;
}

double normalized_distance(const Domain& d, const Point& a, const Point& b) {
  double s = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double t = distance(d[i], a[i], b[i]) / d[i].width();
    s += t * t;
  }
  return std::sqrt(s);
}

namespace {

// Peels `a` (already narrowed to r's slab on components < i) along component i.
void peel(const Domain& d, const Box& r, Box& a, std::size_t i, std::vector<Box>& out) {
  if (i == d.size()) return;  // inside r on every component: removed
  std::vector<Interval> outside, inside;
  difference(d[i], a[i], r[i], outside, inside);
  if (inside.empty()) {
    out.push_back(a);  // misses r: all of it stays
    return;
  }
  const Interval saved = a[i];
  for (const Interval& s : outside) {
    a[i] = s;
    out.push_back(a);
  }
  for (const Interval& s : inside) {
    // A degenerate slab of a non-degenerate interval lies in the closure of the parts outside.
    if (s.degenerate() && !saved.degenerate()) continue;
    a[i] = s;
    peel(d, r, a, i + 1, out);
  }
  a[i] = saved;
}

void intersect_from(const Domain& d, const Box& k, Box& a, std::size_t i, std::vector<Box>& out) {
  if (i == d.size()) {
    out.push_back(a);
    return;
  }
  std::vector<Interval> parts;
  intersection(d[i], a[i], k[i], parts);
  const Interval saved = a[i];
  for (const Interval& s : parts) {
    a[i] = s;
    intersect_from(d, k, a, i + 1, out);
  }
  a[i] = saved;
}

}  // namespace

void subtract(const Domain& d, const Box& a, const Box& r, std::vector<Box>& out) {
  Box work = a;
  peel(d, r, work, 0, out);
}

void intersect(const Domain& d, const Box& a, const Box& k, std::vector<Box>& out) {
  Box work = a;
  intersect_from(d, k, work, 0, out);
}

Box hull(const Domain& d, const std::vector<Box>& boxes) {
  Box h(d.size());
  std::vector<Interval> parts;
  parts.reserve(boxes.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    parts.clear();
    for (const Box& b : boxes)
      parts.push_back(b[i]);
    h[i] = hull(d[i], parts);
  }
  return h;
}

bool canonical_less(const Box& a, const Box& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].lo != b[i].lo) return a[i].lo < b[i].lo;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].hi != b[i].hi) return a[i].hi < b[i].hi;
  return false;
}

}  // namespace intervote
