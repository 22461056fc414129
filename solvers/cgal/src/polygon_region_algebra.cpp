// The box algebra of polygon regions (keep / forbid a box) and the polygon restrictions' sets.

#include "intervote/cgal/exact.hpp"
#include "region_support.hpp"
#include "thin.hpp"

namespace intervote::cgal {

using detail::Seg;

namespace {

using ShapePtr = std::shared_ptr<const PlaneSet>;

// Whether the bounds of two sets meet, in the band or across a seam.
bool near(const PlaneSet& a, const PlaneSet& b, const Plane& plane) {
  if (a.all().meets(b.all())) return true;
  for (const Plane::Shift& t : plane.neighbours())
    if (a.all().meets(b.all().shifted(t.ddx, t.ddy))) return true;
  return false;
}

// Some rectangle of the list contains the set's bounds (then it contains the set).
bool within(const Bounds& b, const Plane::RectList& rs) {
  for (const Plane::Rect& r : rs)
    if (!r.degenerate() && r.x.lo <= b.xlo && b.xhi <= r.x.hi && r.y.lo <= b.ylo && b.yhi <= r.y.hi)
      return true;
  return false;
}

// P ∩ F for regular closed P and F: the regularised intersection, and the lower-dimensional
// rest (where the boundaries touch without the interiors meeting).
ShapePtr meet(const PlaneSet& p, const PlaneSet& f, const Plane& plane, std::vector<Seg>& flat) {
  auto reg = std::make_shared<const PlaneSet>(PlaneSet::intersection(p, f));
  std::vector<Seg> candidates;
  detail::contacts(p, f, plane, candidates);
  for (const Seg& c : candidates)
    detail::clip_out(c, *reg, plane, flat);
  return reg;
}

ShapePtr minus(const PlaneSet& p, const PlaneSet& r) {
  return std::make_shared<const PlaneSet>(PlaneSet::difference(p, r));
}

// s ∩ k and cl(s \ k) for a segment or point k, seen through the seams.
void clip_in_across(const Seg& s, const Seg& k, const Plane& plane, std::vector<Seg>& out) {
  detail::clip_in(s, k, out);
  for (const Plane::Shift& t : plane.neighbours())
    if (detail::bounds(s).meets(detail::bounds(k).shifted(t.ddx, t.ddy)))
      detail::clip_in(s, detail::shifted(k, t), out);
}

void clip_out_across(const Seg& s, const Seg& k, const Plane& plane, std::vector<Seg>& out) {
  std::vector<Seg> left{s}, next;
  auto apply = [&](const Seg& by) {
    next.clear();
    for (const Seg& l : left)
      detail::clip_out(l, by, next);
    left.swap(next);
  };
  apply(k);
  for (const Plane::Shift& t : plane.neighbours())
    if (detail::bounds(s).meets(detail::bounds(k).shifted(t.ddx, t.ddy)))
      apply(detail::shifted(k, t));
  out.insert(out.end(), left.begin(), left.end());
}

}  // namespace

RegionPtr PolygonRegion::keep(const Box& k) const {
  const Domain& d = domain();
  Plane::RectList rs;
  plane_->rectangles(k, rs);
  const Box krest = plane_->rest(k);
  const bool whole_plane = rs.size() == 1 && plane_->whole(rs.front());
  const detail::PlaneParts kp = whole_plane ? detail::PlaneParts{} : detail::plane_parts(rs);
  std::vector<Cell> cells;
  std::vector<Thin> thin;
  BoxList rests;
  std::vector<Seg> flat;
  bool changed = false;
  for (const Cell& c : cells_) {
    rests.clear();
    intersect(d, c.rest, krest, rests);
    const bool rest_same = rests.size() == 1 && intervote::inside(d, c.rest, krest);
    const bool plane_same = whole_plane || within(c.shape->all(), rs);
    changed = changed || !rest_same || !plane_same;
    if (rests.empty()) continue;
    ShapePtr reg = c.shape;
    flat.clear();
    if (!plane_same) {
      reg.reset();
      if (!kp.full.empty() && near(*c.shape, kp.full, *plane_))
        reg = meet(*c.shape, kp.full, *plane_, flat);
      for (const Seg& f : kp.flat)
        detail::clip_in(f, *c.shape, *plane_, flat);
    }
    for (Box& r : rests) {
      if (reg && !reg->empty()) cells.push_back({reg, r});
      for (const Seg& f : flat)
        thin.push_back({f.a, f.b, r});
    }
  }
  for (const Thin& t : thin_) {
    rests.clear();
    intersect(d, t.rest, krest, rests);
    const Seg s{t.a, t.b};
    flat.clear();
    if (whole_plane) {
      flat.push_back(s);
    } else {
      if (!kp.full.empty()) detail::clip_in(s, kp.full, *plane_, flat);
      for (const Seg& f : kp.flat)
        clip_in_across(s, f, *plane_, flat);
    }
    const bool same = flat.size() == 1 && flat.front().a == s.a && flat.front().b == s.b &&
                      rests.size() == 1 && intervote::inside(d, t.rest, krest);
    changed = changed || !same;
    for (Box& r : rests)
      for (const Seg& f : flat)
        thin.push_back({f.a, f.b, r});
  }
  if (!changed)
    if (RegionPtr self = shared_self()) return self;
  return make(std::move(cells), std::move(thin));
}

RegionPtr PolygonRegion::forbid(const Box& r) const {
  const Domain& d = domain();
  Plane::RectList rs;
  plane_->rectangles(r, rs);
  const Box rrest = plane_->rest(r);
  const bool whole_plane = rs.size() == 1 && plane_->whole(rs.front());
  const detail::PlaneParts rp = whole_plane ? detail::PlaneParts{} : detail::plane_parts(rs);
  std::vector<Cell> cells;
  std::vector<Thin> thin;
  BoxList rests;
  std::vector<Seg> out_parts, in_parts;
  bool changed = false;
  for (const Cell& c : cells_) {
    // A degenerate rectangle removes nothing from a set of positive area (closure).
    const bool misses = !cuts(d, c.rest, rrest) ||
                        (!whole_plane && (rp.full.empty() || !rp.full.all().meets(c.shape->all())));
    if (misses) {
      cells.push_back(c);
      continue;
    }
    changed = true;
    // cl(P×B \ Rp×Rb) = cl(P \ Rp) × B  ∪  (P ∩ Rp) × cl(B \ Rb), peeled like boxes.
    if (!whole_plane) {
      ShapePtr outside = minus(*c.shape, rp.full);
      if (!outside->empty()) cells.push_back({outside, c.rest});
    }
    rests.clear();
    subtract(d, c.rest, rrest, rests);
    if (rests.empty()) continue;
    ShapePtr inside = c.shape;
    if (!whole_plane) {
      inside = std::make_shared<const PlaneSet>(PlaneSet::intersection(*c.shape, rp.full));
    }
    if (inside->empty()) continue;
    for (Box& b : rests)
      cells.push_back({inside, b});
  }
  for (const Thin& t : thin_) {
    if (!cuts(d, t.rest, rrest)) {
      thin.push_back(t);
      continue;
    }
    const Seg s{t.a, t.b};
    out_parts.clear();
    in_parts.clear();
    if (whole_plane) {
      in_parts.push_back(s);
    } else if (!rp.full.empty()) {
      detail::clip_out(s, rp.full, *plane_, out_parts);
      detail::clip_in(s, rp.full, *plane_, in_parts);
    } else {
      std::vector<Seg> left{s}, next;
      for (const Seg& f : rp.flat) {
        next.clear();
        for (const Seg& l : left)
          clip_out_across(l, f, *plane_, next);
        left.swap(next);
      }
      out_parts = left;
      for (const Seg& f : rp.flat)
        clip_in_across(s, f, *plane_, in_parts);
    }
    const bool same =
        out_parts.size() == 1 && out_parts.front().a == s.a && out_parts.front().b == s.b;
    changed = changed || !same;
    for (const Seg& o : out_parts)
      thin.push_back({o.a, o.b, t.rest});
    rests.clear();
    subtract(d, t.rest, rrest, rests);
    for (const Seg& i : in_parts) {
      // A point of a segment's slab lies in the closure of the parts outside it.
      if (i.point() && !s.point()) continue;
      for (const Box& b : rests)
        thin.push_back({i.a, i.b, b});
    }
  }
  if (!changed)
    if (RegionPtr self = shared_self()) return self;
  return make(std::move(cells), std::move(thin));
}

RegionPtr PolygonRegion::keep_set(const PlaneSet& f) const {
  std::vector<Cell> cells;
  std::vector<Thin> thin;
  std::vector<Seg> flat;
  for (const Cell& c : cells_) {
    if (!near(*c.shape, f, *plane_)) continue;
    flat.clear();
    ShapePtr reg = meet(*c.shape, f, *plane_, flat);
    if (!reg->empty()) cells.push_back({reg, c.rest});
    for (const Seg& s : flat)
      thin.push_back({s.a, s.b, c.rest});
  }
  for (const Thin& t : thin_) {
    flat.clear();
    detail::clip_in(Seg{t.a, t.b}, f, *plane_, flat);
    for (const Seg& s : flat)
      thin.push_back({s.a, s.b, t.rest});
  }
  return make(std::move(cells), std::move(thin));
}

RegionPtr PolygonRegion::forbid_set(const PlaneSet& r) const {
  std::vector<Cell> cells;
  std::vector<Thin> thin;
  std::vector<Seg> flat;
  bool changed = false;
  for (const Cell& c : cells_) {
    if (!r.all().meets(c.shape->all())) {
      cells.push_back(c);
      continue;
    }
    changed = true;
    ShapePtr left = minus(*c.shape, r);
    if (!left->empty()) cells.push_back({left, c.rest});
  }
  for (const Thin& t : thin_) {
    flat.clear();
    detail::clip_out(Seg{t.a, t.b}, r, *plane_, flat);
    changed = changed || !(flat.size() == 1 && flat.front().a == t.a && flat.front().b == t.b);
    for (const Seg& s : flat)
      thin.push_back({s.a, s.b, t.rest});
  }
  if (!changed)
    if (RegionPtr self = shared_self()) return self;
  return make(std::move(cells), std::move(thin));
}

}  // namespace intervote::cgal
