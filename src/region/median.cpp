#include "intervote/region/median.hpp"

namespace intervote {

namespace {

// The median repair, once for every kind of set: m becomes the hull's midpoint, then, when the
// set does not hold it, the set's nearest point (nearest_into replaces m; false when none).
template <class Contains, class NearestInto>
bool repaired_median(const Domain& d, const Box& hull, Point& m, const Point* whole_circle,
                     Contains&& contains, NearestInto&& nearest_into) {
  m.resize(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    m[i] = whole_circle && d[i].circular && width(d[i], hull[i]) >= d[i].width()
               ? (*whole_circle)[i]
               : midpoint(d[i], hull[i]);
  return contains(m) || nearest_into(m);
}

}  // namespace

bool median_point(const Domain& d, std::span<const Box> boxes, const Box& hull, Point& m,
                  const Point* whole_circle) {
  if (boxes.empty()) return false;
  return repaired_median(
      d, hull, m, whole_circle, [&](const Point& x) { return contains(d, boxes, x); },
      [&](Point& x) {
        const Box& b = boxes[nearest_box(d, boxes, x)];
        for (std::size_t i = 0; i < d.size(); ++i)
          x[i] = nearest(d[i], b[i], x[i]);
        return true;
      });
}

std::optional<Point> median_point(const Region& r, const Box& hull, const Point* whole_circle) {
  if (r.empty()) return std::nullopt;
  Point m;
  if (const BoxList* boxes = r.as_boxes()) {
    median_point(r.domain(), as_span(*boxes), hull, m, whole_circle);
    return m;
  }
  const bool found = repaired_median(
      r.domain(), hull, m, whole_circle, [&](const Point& x) { return r.contains(x); },
      [&](Point& x) {
        std::optional<Point> p = r.nearest(x);
        if (p) x = std::move(*p);
        return p.has_value();
      });
  if (!found) return std::nullopt;
  return m;
}

std::optional<Point> median_point(const Region& r) {
  if (r.empty()) return std::nullopt;
  return median_point(r, r.hull());
}

}  // namespace intervote
