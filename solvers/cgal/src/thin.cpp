#include "thin.hpp"

#include <algorithm>

#include <CGAL/intersections.h>

namespace intervote::cgal::detail {

namespace {

using Vector_2 = Kernel::Vector_2;

void edges(const Polygon_with_holes_2& p, std::vector<Segment_2>& out) {
  out.clear();
  for (auto e = p.outer_boundary().edges_begin(); e != p.outer_boundary().edges_end(); ++e)
    out.push_back(*e);
  for (const Polygon_2& h : p.holes())
    for (auto e = h.edges_begin(); e != h.edges_end(); ++e)
      out.push_back(*e);
}

Bounds bounds(const Segment_2& e) {
  Bounds b;
  b.add(e.source());
  b.add(e.target());
  return b;
}

// Two segments that meet other than by crossing at a point interior to both.
bool proper_crossing(const Segment_2& e, const Segment_2& h) {
  const CGAL::Orientation o1 = CGAL::orientation(e.source(), e.target(), h.source());
  const CGAL::Orientation o2 = CGAL::orientation(e.source(), e.target(), h.target());
  if (o1 == CGAL::COLLINEAR || o2 == CGAL::COLLINEAR || o1 == o2) return false;
  const CGAL::Orientation o3 = CGAL::orientation(h.source(), h.target(), e.source());
  const CGAL::Orientation o4 = CGAL::orientation(h.source(), h.target(), e.target());
  return o3 != CGAL::COLLINEAR && o4 != CGAL::COLLINEAR && o3 != o4;
}

// Appends the intersection of two segments known to meet (a point or a segment).
template <class Out>
void meet_points(const Segment_2& e, const Segment_2& h, Out&& out) {
  const auto r = CGAL::intersection(e, h);
  if (!r) return;
  if (const Point_2* q = boost::get<Point_2>(&*r)) {
    out(*q, *q);
  } else if (const Segment_2* g = boost::get<Segment_2>(&*r)) {
    out(g->source(), g->target());
  }
}

struct Piece {
  Point_2 a, b;  // a == b: a point of the subdivision, else the open segment between them
  CGAL::Oriented_side side;
};

CGAL::Oriented_side worst_to_best(CGAL::Oriented_side a, CGAL::Oriented_side b) {
  return static_cast<int>(a) >= static_cast<int>(b) ? a : b;
}

// s (not a point) cut where it meets the boundary of X, and the side of X each part lies on.
// With `seams`, X is also seen through the plane's seams (the best side over the twins).
void subdivide(const Seg& s, const PlaneSet& x, const Plane* seams, std::vector<Piece>& out) {
  const Segment_2 seg(s.a, s.b);
  const Bounds bs = bounds(s);
  std::vector<Point_2> cuts{s.a, s.b};
  std::vector<Segment_2> es;
  auto collect = [&](const Plane::Shift* t) {
    for (std::size_t k = 0; k < x.polygons().size(); ++k) {
      const Bounds bk = t ? x.bounds()[k].shifted(t->ddx, t->ddy) : x.bounds()[k];
      if (!bk.meets(bs)) continue;
      if (t) {
        edges(shifted(x.polygons()[k], *t), es);
      } else {
        edges(x.polygons()[k], es);
      }
      for (const Segment_2& e : es) {
        if (!bounds(e).meets(bs) || !CGAL::do_intersect(seg, e)) continue;
        meet_points(seg, e, [&](const Point_2& p, const Point_2& q) {
          cuts.push_back(p);
          if (q != p) cuts.push_back(q);
        });
      }
    }
  };
  collect(nullptr);
  if (seams)
    for (const Plane::Shift& t : seams->neighbours())
      collect(&t);
  const bool forward = CGAL::compare_xy(s.a, s.b) == CGAL::SMALLER;
  std::sort(cuts.begin(), cuts.end(), [forward](const Point_2& p, const Point_2& q) {
    return CGAL::compare_xy(p, q) == (forward ? CGAL::SMALLER : CGAL::LARGER);
  });
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<Point_2> twins;
  auto side = [&](const Point_2& p) {
    if (!seams) return x.side(p);
    seams->twins(p, twins);
    CGAL::Oriented_side best = CGAL::ON_NEGATIVE_SIDE;
    for (const Point_2& t : twins)
      best = worst_to_best(best, x.side(t));
    return best;
  };
  out.clear();
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    out.push_back({cuts[k], cuts[k], side(cuts[k])});
    if (k + 1 < cuts.size())
      out.push_back({cuts[k], cuts[k + 1], side(CGAL::midpoint(cuts[k], cuts[k + 1]))});
  }
}

CGAL::Oriented_side point_side(const Point_2& p, const PlaneSet& x, const Plane* seams) {
  if (!seams) return x.side(p);
  std::vector<Point_2> twins;
  seams->twins(p, twins);
  CGAL::Oriented_side best = CGAL::ON_NEGATIVE_SIDE;
  for (const Point_2& t : twins)
    best = worst_to_best(best, x.side(t));
  return best;
}

bool on(const Seg& k, const Point_2& p) {
  return k.point() ? k.a == p : Segment_2(k.a, k.b).has_on(p);
}

}  // namespace

Bounds bounds(const Seg& s) {
  Bounds b;
  b.add(s.a);
  b.add(s.b);
  return b;
}

Seg shifted(const Seg& s, const Plane::Shift& t) {
  const Vector_2 v(t.dx, t.dy);
  return {s.a + v, s.b + v};
}

Polygon_with_holes_2 shifted(const Polygon_with_holes_2& p, const Plane::Shift& t) {
  const Vector_2 v(t.dx, t.dy);
  auto move = [&](const Polygon_2& ring) {
    Polygon_2 r;
    for (const Point_2& q : ring.vertices())
      r.push_back(q + v);
    return r;
  };
  Polygon_with_holes_2 out(move(p.outer_boundary()));
  for (const Polygon_2& h : p.holes())
    out.add_hole(move(h));
  return out;
}

void clip_in(const Seg& s, const PlaneSet& x, const Plane& plane, std::vector<Seg>& out) {
  if (s.point()) {
    if (point_side(s.a, x, &plane) != CGAL::ON_NEGATIVE_SIDE) out.push_back(s);
    return;
  }
  std::vector<Piece> pieces;
  subdivide(s, x, &plane, pieces);
  // Runs of pieces in X start and end with a point (X is closed).
  std::size_t k = 0;
  while (k < pieces.size()) {
    if (pieces[k].side == CGAL::ON_NEGATIVE_SIDE) {
      ++k;
      continue;
    }
    std::size_t last = k;
    while (last + 1 < pieces.size() && pieces[last + 1].side != CGAL::ON_NEGATIVE_SIDE)
      ++last;
    out.push_back({pieces[k].a, pieces[last].b});
    k = last + 1;
  }
}

void clip_out(const Seg& s, const PlaneSet& x, const Plane& plane, std::vector<Seg>& out) {
  if (s.point()) {
    if (point_side(s.a, x, &plane) == CGAL::ON_NEGATIVE_SIDE) out.push_back(s);
    return;
  }
  std::vector<Piece> pieces;
  subdivide(s, x, &plane, pieces);
  // The closure of the open parts outside X; two of them that a single point of X separates
  // share that point in the closure, so they are one segment.
  std::size_t k = 1;
  while (k < pieces.size()) {
    if (pieces[k].side != CGAL::ON_NEGATIVE_SIDE) {
      k += 2;
      continue;
    }
    std::size_t last = k;
    while (last + 2 < pieces.size() && pieces[last + 2].side == CGAL::ON_NEGATIVE_SIDE)
      last += 2;
    out.push_back({pieces[k].a, pieces[last].b});
    k = last + 2;
  }
}

InteriorMeet interior_meet(const Seg& s, const PlaneSet& x) {
  if (s.point()) {
    const bool in = x.side(s.a) == CGAL::ON_POSITIVE_SIDE;
    return {in, in};
  }
  std::vector<Piece> pieces;
  subdivide(s, x, nullptr, pieces);
  InteriorMeet m{false, true};
  for (const Piece& p : pieces) {
    const bool in = p.side == CGAL::ON_POSITIVE_SIDE;
    m.some = m.some || in;
    m.all = m.all && in;
  }
  return m;
}

void clip_in(const Seg& s, const Seg& k, std::vector<Seg>& out) {
  if (s.point()) {
    if (on(k, s.a)) out.push_back(s);
    return;
  }
  if (k.point()) {
    if (on(s, k.a)) out.push_back(k);
    return;
  }
  const Segment_2 a(s.a, s.b), b(k.a, k.b);
  if (!CGAL::do_intersect(a, b)) return;
  meet_points(a, b, [&](const Point_2& p, const Point_2& q) { out.push_back({p, q}); });
}

void clip_out(const Seg& s, const Seg& k, std::vector<Seg>& out) {
  if (s.point()) {
    if (!on(k, s.a)) out.push_back(s);
    return;
  }
  if (k.point()) {
    out.push_back(s);  // closure: a point removed from a segment leaves it whole
    return;
  }
  const Segment_2 a(s.a, s.b), b(k.a, k.b);
  std::optional<Seg> overlap;
  if (CGAL::do_intersect(a, b))
    meet_points(a, b, [&](const Point_2& p, const Point_2& q) {
      if (p != q) overlap = Seg{p, q};
    });
  if (!overlap) {
    out.push_back(s);
    return;
  }
  // Order the overlap's ends along s.
  Point_2 g1 = overlap->a, g2 = overlap->b;
  if (CGAL::compare_distance_to_point(s.a, g2, g1) == CGAL::SMALLER) std::swap(g1, g2);
  if (s.a != g1) out.push_back({s.a, g1});
  if (g2 != s.b) out.push_back({g2, s.b});
}

void contacts(const PlaneSet& p, const PlaneSet& f, const Plane& plane, std::vector<Seg>& out) {
  std::vector<Segment_2> pe, fe;
  auto run = [&](const Plane::Shift* t) {
    const Bounds fall = t ? f.all().shifted(t->ddx, t->ddy) : f.all();
    if (!p.all().meets(fall)) return;
    for (std::size_t i = 0; i < p.polygons().size(); ++i) {
      if (!p.bounds()[i].meets(fall)) continue;
      edges(p.polygons()[i], pe);
      for (std::size_t k = 0; k < f.polygons().size(); ++k) {
        const Bounds bk = t ? f.bounds()[k].shifted(t->ddx, t->ddy) : f.bounds()[k];
        if (!p.bounds()[i].meets(bk)) continue;
        edges(t ? shifted(f.polygons()[k], *t) : f.polygons()[k], fe);
        for (const Segment_2& e : pe) {
          const Bounds be = bounds(e);
          if (!be.meets(bk)) continue;
          for (const Segment_2& h : fe) {
            if (!be.meets(bounds(h)) || !CGAL::do_intersect(e, h) || proper_crossing(e, h))
              continue;
            meet_points(e, h, [&](const Point_2& a, const Point_2& b) { out.push_back({a, b}); });
          }
        }
      }
    }
  };
  run(nullptr);
  for (const Plane::Shift& t : plane.neighbours())
    run(&t);
}

bool meets(const Polygon_with_holes_2& a, const Bounds& ba, const Polygon_with_holes_2& b,
           const Bounds& bb, const Plane::Shift* t) {
  const Bounds b2 = t ? bb.shifted(t->ddx, t->ddy) : bb;
  if (!ba.meets(b2)) return false;
  const Polygon_with_holes_2 moved = t ? shifted(b, *t) : Polygon_with_holes_2();
  const Polygon_with_holes_2& g = t ? moved : b;
  std::vector<Segment_2> ae, ge;
  edges(a, ae);
  edges(g, ge);
  for (const Segment_2& e : ae) {
    const Bounds be = bounds(e);
    if (!be.meets(b2)) continue;
    for (const Segment_2& h : ge)
      if (be.meets(bounds(h)) && CGAL::do_intersect(e, h)) return true;
  }
  // Boundaries apart: one contains the other or they are apart.
  return side(g, a.outer_boundary()[0]) != CGAL::ON_NEGATIVE_SIDE ||
         side(a, g.outer_boundary()[0]) != CGAL::ON_NEGATIVE_SIDE;
}

bool meets(const Seg& s, const Polygon_with_holes_2& p, const Bounds& bp, const Plane::Shift* t) {
  const Bounds b2 = t ? bp.shifted(t->ddx, t->ddy) : bp;
  const Bounds bs = bounds(s);
  if (!bs.meets(b2)) return false;
  const Polygon_with_holes_2 moved = t ? shifted(p, *t) : Polygon_with_holes_2();
  const Polygon_with_holes_2& g = t ? moved : p;
  if (side(g, s.a) != CGAL::ON_NEGATIVE_SIDE) return true;
  if (s.point()) return false;
  const Segment_2 seg(s.a, s.b);
  std::vector<Segment_2> ge;
  edges(g, ge);
  for (const Segment_2& h : ge)
    if (bounds(h).meets(bs) && CGAL::do_intersect(seg, h)) return true;
  return false;
}

bool meets(const Seg& s, const Seg& k) {
  if (s.point()) return on(k, s.a);
  if (k.point()) return on(s, k.a);
  return CGAL::do_intersect(Segment_2(s.a, s.b), Segment_2(k.a, k.b));
}

}  // namespace intervote::cgal::detail
