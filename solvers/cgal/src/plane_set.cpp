#include "intervote/cgal/plane_set.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace intervote::cgal {

void Bounds::add(const Bounds& b) {
  xlo = std::min(xlo, b.xlo);
  xhi = std::max(xhi, b.xhi);
  ylo = std::min(ylo, b.ylo);
  yhi = std::max(yhi, b.yhi);
}

void Bounds::add(const Point_2& p) {
  const auto x = CGAL::to_interval(p.x()), y = CGAL::to_interval(p.y());
  xlo = std::min(xlo, x.first);
  xhi = std::max(xhi, x.second);
  ylo = std::min(ylo, y.first);
  yhi = std::max(yhi, y.second);
}

Bounds Bounds::shifted(double dx, double dy) const {
  if (empty() || (dx == 0 && dy == 0)) return *this;
  // Outward again, by more than the rounding of the sum and of the period itself: the shifted
  // bounds must still contain the exactly shifted set.
  auto pad = [](double v, double d) { return (std::fabs(v) + std::fabs(d)) * 0x1p-50; };
  return {xlo + dx - pad(xlo, dx), xhi + dx + pad(xhi, dx), ylo + dy - pad(ylo, dy),
          yhi + dy + pad(yhi, dy)};
}

std::pair<double, double> tight_interval(const FT& v) {
  const auto approx = CGAL::to_interval(v);
  if (approx.first == approx.second) return approx;
  return CGAL::to_interval(CGAL::exact(v));
}

Bounds exact_bounds(const Polygon_2& p) {
  Bounds approx;
  for (const Point_2& v : p.vertices())
    approx.add(v);
  // Only a vertex whose interval reaches past every other vertex's interval can be extreme.
  double min_xhi = approx.xhi, max_xlo = approx.xlo, min_yhi = approx.yhi, max_ylo = approx.ylo;
  for (const Point_2& v : p.vertices()) {
    const auto x = CGAL::to_interval(v.x()), y = CGAL::to_interval(v.y());
    min_xhi = std::min(min_xhi, x.second);
    max_xlo = std::max(max_xlo, x.first);
    min_yhi = std::min(min_yhi, y.second);
    max_ylo = std::max(max_ylo, y.first);
  }
  Bounds out;
  for (const Point_2& v : p.vertices()) {
    const auto x = CGAL::to_interval(v.x()), y = CGAL::to_interval(v.y());
    if (x.first <= min_xhi) out.xlo = std::min(out.xlo, tight_interval(v.x()).first);
    if (x.second >= max_xlo) out.xhi = std::max(out.xhi, tight_interval(v.x()).second);
    if (y.first <= min_yhi) out.ylo = std::min(out.ylo, tight_interval(v.y()).first);
    if (y.second >= max_ylo) out.yhi = std::max(out.yhi, tight_interval(v.y()).second);
  }
  return out;
}

PlaneSet::PlaneSet(std::unique_ptr<Polygon_set_2> set) : set_(std::move(set)) {
  if (!set_) return;
  polygons_.reserve(set_->number_of_polygons_with_holes());
  set_->polygons_with_holes(std::back_inserter(polygons_));
  index();
}

PlaneSet::PlaneSet(const Polygon_2& p)
    : set_(std::make_unique<Polygon_set_2>(p)), polygons_{Polygon_with_holes_2(p)} {
  index();
}

PlaneSet PlaneSet::from_disjoint(std::vector<Polygon_with_holes_2> polygons) {
  PlaneSet out;
  out.set_ = polygons.size() == 1 ? std::make_unique<Polygon_set_2>(polygons.front())
                                  : std::make_unique<Polygon_set_2>();
  if (polygons.size() > 1) out.set_->insert(polygons.begin(), polygons.end());
  out.polygons_ = std::move(polygons);
  out.index();
  return out;
}

namespace {

// Runs a Boolean with both operands locked (once when they are the same set).
template <class Op>
std::unique_ptr<Polygon_set_2> locked(std::mutex& a, std::mutex& b, Op&& op) {
  auto s = std::make_unique<Polygon_set_2>();
  if (&a == &b) {
    const std::lock_guard<std::mutex> hold(a);
    op(*s);
  } else {
    const std::scoped_lock hold(a, b);
    op(*s);
  }
  return s;
}

}  // namespace

PlaneSet PlaneSet::intersection(const PlaneSet& a, const PlaneSet& b) {
  return PlaneSet(
      locked(*a.in_use_, *b.in_use_, [&](Polygon_set_2& s) { s.intersection(a.set(), b.set()); }));
}

PlaneSet PlaneSet::difference(const PlaneSet& a, const PlaneSet& b) {
  return PlaneSet(
      locked(*a.in_use_, *b.in_use_, [&](Polygon_set_2& s) { s.difference(a.set(), b.set()); }));
}

PlaneSet PlaneSet::join(const PlaneSet& a, const PlaneSet& b) {
  return PlaneSet(
      locked(*a.in_use_, *b.in_use_, [&](Polygon_set_2& s) { s.join(a.set(), b.set()); }));
}

const Polygon_set_2& PlaneSet::set() const {
  static const Polygon_set_2 empty;
  return set_ ? *set_ : empty;
}

void PlaneSet::index() {
  // CGAL's arrangement segments compute their supporting line on first use and cache it in
  // mutable members: done here, before the set can be shared, so that Booleans reading it from
  // several threads only read.
  if (set_)
    for (auto e = set_->arrangement().edges_begin(); e != set_->arrangement().edges_end(); ++e)
      e->curve().line();
  bounds_.clear();
  bounds_.reserve(polygons_.size());
  all_ = Bounds{};
  for (const Polygon_with_holes_2& p : polygons_) {
    Bounds b;
    for (const Point_2& v : p.outer_boundary().vertices())
      b.add(v);
    bounds_.push_back(b);
    all_.add(b);
  }
}

FT PlaneSet::area() const {
  FT a = 0;
  for (const Polygon_with_holes_2& p : polygons_) {
    a += p.outer_boundary().area();
    for (const Polygon_2& h : p.holes())
      a += h.area();  // holes run clockwise: negative area
  }
  return a;
}

CGAL::Oriented_side side(const Polygon_with_holes_2& pwh, const Point_2& p) {
  const CGAL::Bounded_side outer = pwh.outer_boundary().bounded_side(p);
  if (outer == CGAL::ON_UNBOUNDED_SIDE) return CGAL::ON_NEGATIVE_SIDE;
  if (outer == CGAL::ON_BOUNDARY) return CGAL::ON_ORIENTED_BOUNDARY;
  for (const Polygon_2& h : pwh.holes()) {
    const CGAL::Bounded_side in_hole = h.bounded_side(p);
    if (in_hole == CGAL::ON_BOUNDED_SIDE) return CGAL::ON_NEGATIVE_SIDE;
    if (in_hole == CGAL::ON_BOUNDARY) return CGAL::ON_ORIENTED_BOUNDARY;
  }
  return CGAL::ON_POSITIVE_SIDE;
}

CGAL::Oriented_side PlaneSet::side(const Point_2& p) const {
  Bounds at;
  at.add(p);
  CGAL::Oriented_side best = CGAL::ON_NEGATIVE_SIDE;
  for (std::size_t k = 0; k < polygons_.size(); ++k) {
    if (!bounds_[k].meets(at)) continue;
    const CGAL::Oriented_side s = cgal::side(polygons_[k], p);
    if (s == CGAL::ON_POSITIVE_SIDE) return s;  // the interiors of the polygons are disjoint
    if (s == CGAL::ON_ORIENTED_BOUNDARY) best = s;
  }
  return best;
}

}  // namespace intervote::cgal
