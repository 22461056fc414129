#include "intervote/cgal/plane.hpp"

#include <algorithm>

#include "intervote/error.hpp"

namespace intervote::cgal {

Plane::Plane(const Domain& d, std::size_t first, std::size_t second)
    : first_(first), second_(second) {
  if (first >= second || second >= d.size())
    throw Error("Plane: needs two components first < second of the domain");
  x_ = d[first];
  y_ = d[second];
  // Exact periods: max - min in doubles may round.
  const FT px = x_.circular ? FT(x_.max) - FT(x_.min) : FT(0);
  const FT py = y_.circular ? FT(y_.max) - FT(y_.min) : FT(0);
  const double dpx = x_.circular ? x_.width() : 0.0, dpy = y_.circular ? y_.width() : 0.0;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) {
      if ((i == 0 && j == 0) || (i != 0 && !x_.circular) || (j != 0 && !y_.circular)) continue;
      neighbours_.push_back({i * px, j * py, i * dpx, j * dpy});
    }
}

void Plane::twins(const Point_2& p, std::vector<Point_2>& out) const {
  out.clear();
  out.push_back(p);
  auto other = [](const Component& c, const FT& v, FT& twin) {
    if (!c.circular) return false;
    if (v == FT(c.min)) {
      twin = FT(c.max);
      return true;
    }
    if (v == FT(c.max)) {
      twin = FT(c.min);
      return true;
    }
    return false;
  };
  FT tx, ty;
  const bool on_x = other(x_, p.x(), tx), on_y = other(y_, p.y(), ty);
  if (on_x) out.emplace_back(tx, p.y());
  if (on_y) out.emplace_back(p.x(), ty);
  if (on_x && on_y) out.emplace_back(tx, ty);
}

void Plane::cut(const Component& c, const Interval& v, IntervalList& out) {
  if (!c.circular || v.lo <= v.hi) {
    out.push_back(v);
    return;
  }
  out.push_back({v.lo, c.max});
  if (v.hi > c.min) out.push_back({c.min, v.hi});  // [350, 0] is [350, 360] alone
}

void Plane::rectangles(const Box& b, RectList& out) const {
  IntervalList xs, ys;
  cut(x_, b[first_], xs);
  cut(y_, b[second_], ys);
  for (const Interval& x : xs)
    for (const Interval& y : ys)
      out.push_back({x, y});
}

Polygon_2 Plane::polygon(const Rect& r) {
  Polygon_2 p;
  p.push_back(Point_2(r.x.lo, r.y.lo));
  p.push_back(Point_2(r.x.hi, r.y.lo));
  p.push_back(Point_2(r.x.hi, r.y.hi));
  p.push_back(Point_2(r.x.lo, r.y.hi));
  return p;
}

std::pair<Point_2, Point_2> Plane::ends(const Rect& r) {
  return {Point_2(r.x.lo, r.y.lo), Point_2(r.x.hi, r.y.hi)};
}

bool Plane::whole(const Rect& r) const {
  return r.x.lo <= x_.min && r.x.hi >= x_.max && r.y.lo <= y_.min && r.y.hi >= y_.max;
}

Box Plane::rest(const Box& b) const {
  Box r = b;
  r[first_] = {x_.min, x_.max};
  r[second_] = {y_.min, y_.max};
  return r;
}

}  // namespace intervote::cgal
