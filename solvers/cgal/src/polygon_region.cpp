#include "intervote/cgal/exact.hpp"

#include <algorithm>
#include <cmath>

#include "intervote/linear/polytope.hpp"
#include "intervote/restriction/restriction.hpp"
#include "region_support.hpp"
#include "thin.hpp"

namespace intervote::cgal {

using detail::Seg;

namespace {

bool collinear(const Seg& s, const Seg& t) {
  return CGAL::orientation(s.a, s.b, t.a) == CGAL::COLLINEAR &&
         CGAL::orientation(s.a, s.b, t.b) == CGAL::COLLINEAR;
}

// Thin parts on the seam line x = max are kept on x = min (the same line), so that parts on the
// seam compare without twins; then duplicates, points on segments and overlapping collinear
// segments of one box are merged.
void normalise(const Plane& plane, std::vector<PolygonRegion::Thin>& thin) {
  for (PolygonRegion::Thin& t : thin) {
    for (const Plane::Shift& s : plane.neighbours()) {
      const bool back_x =
          s.dy == 0 && s.dx < 0 && t.a.x() == FT(plane.x().max) && t.b.x() == FT(plane.x().max);
      const bool back_y =
          s.dx == 0 && s.dy < 0 && t.a.y() == FT(plane.y().max) && t.b.y() == FT(plane.y().max);
      if (back_x || back_y) {
        const Seg moved = detail::shifted(Seg{t.a, t.b}, s);
        t.a = moved.a;
        t.b = moved.b;
      }
    }
  }
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t i = 0; i < thin.size() && !changed; ++i) {
      for (std::size_t j = 0; j < thin.size() && !changed; ++j) {
        if (i == j || !(thin[i].rest == thin[j].rest)) continue;
        const Seg s{thin[i].a, thin[i].b}, t{thin[j].a, thin[j].b};
        bool drop = false;
        if (t.point()) {
          drop = detail::meets(t, s) && (!s.point() || j > i);
        } else if (!s.point() && collinear(s, t) && detail::meets(s, t)) {
          // The union of two overlapping collinear segments: from the first to the last end.
          std::array<Point_2, 4> ends{s.a, s.b, t.a, t.b};
          std::sort(ends.begin(), ends.end(), [](const Point_2& p, const Point_2& q) {
            return CGAL::compare_xy(p, q) == CGAL::SMALLER;
          });
          thin[i].a = ends.front();
          thin[i].b = ends.back();
          drop = true;
        }
        if (drop) {
          thin.erase(thin.begin() + static_cast<std::ptrdiff_t>(j));
          changed = true;
        }
      }
    }
  }
}

}  // namespace

PolygonRegion::PolygonRegion(std::shared_ptr<const Domain> domain, const Plane& plane,
                             std::vector<Cell> cells)
    : PolygonRegion(std::move(domain), plane, std::move(cells), {}) {}

PolygonRegion::PolygonRegion(std::shared_ptr<const Domain> domain, const Plane& plane,
                             std::vector<Cell> cells, std::vector<Thin> thin)
    : Region(std::move(domain)),
      plane_(std::make_shared<const Plane>(plane)),
      thin_(std::move(thin)) {
  // Cells over the same box are one polygon set (their interiors are disjoint: join merges
  // shared edges).
  for (Cell& c : cells) {
    if (c.shape->empty()) continue;
    auto same =
        std::find_if(cells_.begin(), cells_.end(), [&](const Cell& o) { return o.rest == c.rest; });
    if (same == cells_.end()) {
      cells_.push_back(std::move(c));
      continue;
    }
    same->shape = std::make_shared<const PlaneSet>(PlaneSet::join(*same->shape, *c.shape));
  }
  if (!thin_.empty()) normalise(*plane_, thin_);
}

PolygonRegion::~PolygonRegion() = default;

bool PolygonRegion::empty() const {
  return cells_.empty() && thin_.empty();
}

std::shared_ptr<PolygonRegion> PolygonRegion::from_boxes(std::shared_ptr<const Domain> domain,
                                                         std::size_t first, std::size_t second,
                                                         std::span<const Box> boxes) {
  const Plane plane(*domain, first, second);
  return from_boxes(std::move(domain), plane, boxes);
}

std::shared_ptr<PolygonRegion> PolygonRegion::from_boxes(std::shared_ptr<const Domain> domain,
                                                         const Plane& plane,
                                                         std::span<const Box> boxes) {
  std::vector<Box> rests;
  std::vector<std::vector<Polygon_2>> rects;
  std::vector<Thin> thin;
  Plane::RectList rs;
  for (const Box& b : boxes) {
    rs.clear();
    plane.rectangles(b, rs);
    Box rest = plane.rest(b);
    for (const Plane::Rect& r : rs) {
      if (r.degenerate()) {
        const auto [a, e] = Plane::ends(r);
        thin.push_back({a, e, rest});
        continue;
      }
      auto at = std::find(rests.begin(), rests.end(), rest);
      if (at == rests.end()) {
        rests.push_back(rest);
        rects.emplace_back();
        at = rests.end() - 1;
      }
      rects[static_cast<std::size_t>(at - rests.begin())].push_back(Plane::polygon(r));
    }
  }
  std::vector<Cell> cells;
  for (std::size_t k = 0; k < rests.size(); ++k) {
    // Boxes of a union share edges: join, not insert.
    std::shared_ptr<const PlaneSet> shape;
    if (rects[k].size() == 1) {
      shape = std::make_shared<const PlaneSet>(rects[k].front());
    } else {
      auto s = std::make_unique<Polygon_set_2>();
      s->join(rects[k].begin(), rects[k].end());
      shape = std::make_shared<const PlaneSet>(std::move(s));
    }
    cells.push_back({std::move(shape), std::move(rests[k])});
  }
  return std::make_shared<PolygonRegion>(std::move(domain), plane, std::move(cells),
                                         std::move(thin));
}

std::shared_ptr<PolygonRegion> PolygonRegion::from_polytopes(
    std::shared_ptr<const Domain> domain, const Plane& plane,
    std::span<const linear::Polytope> parts) {
  std::vector<Box> boxes;
  std::vector<Box> rests;
  std::vector<std::vector<Polygon_2>> polygons;
  std::vector<Thin> thin;
  for (const linear::Polytope& p : parts) {
    for (std::size_t c : p.over)
      if (c != plane.first() && c != plane.second()) return nullptr;
    if (p.is_box()) {
      boxes.push_back(p.box);
      continue;
    }
    // The vertices, exactly: each the meeting of two lines whose coefficients are doubles.
    std::vector<Point_2> vs;
    for (const auto& [l1, l2] : linear::polygon_vertices(p, plane.first(), plane.second())) {
      const Kernel::Line_2 a(FT(l1.a), FT(l1.b), -FT(l1.c)), b(FT(l2.a), FT(l2.b), -FT(l2.c));
      const auto meet = CGAL::intersection(a, b);
      const Point_2* v = meet ? boost::get<Point_2>(&*meet) : nullptr;
      if (!v) continue;  // the lines of a vertex are never parallel
      if (vs.empty() || (*v != vs.back() && *v != vs.front())) vs.push_back(*v);
    }
    const Box rest = plane.rest(p.box);
    bool flat = vs.size() < 3;
    for (std::size_t k = 2; k < vs.size() && flat; ++k)
      flat = CGAL::collinear(vs[0], vs[1], vs[k]);
    if (vs.empty()) continue;
    if (flat) {
      // A segment or a point: its two extreme vertices.
      auto lo = std::min_element(vs.begin(), vs.end()), hi = std::max_element(vs.begin(), vs.end());
      thin.push_back({*lo, *hi, rest});
      continue;
    }
    auto at = std::find(rests.begin(), rests.end(), rest);
    if (at == rests.end()) {
      rests.push_back(rest);
      polygons.emplace_back();
      at = rests.end() - 1;
    }
    polygons[static_cast<std::size_t>(at - rests.begin())].emplace_back(vs.begin(), vs.end());
  }
  auto region = from_boxes(domain, plane, boxes);
  std::vector<Cell> cells = region->polygon_cells();
  std::vector<Thin> thin_all = region->thin_parts();
  thin_all.insert(thin_all.end(), thin.begin(), thin.end());
  for (std::size_t k = 0; k < rests.size(); ++k) {
    auto s = std::make_unique<Polygon_set_2>();
    s->join(polygons[k].begin(), polygons[k].end());
    // Cells of one rest from the boxes and from the polytopes are one set.
    for (auto c = cells.begin(); c != cells.end(); ++c)
      if (c->rest == rests[k]) {
        s->join(c->shape->set());
        cells.erase(c);
        break;
      }
    cells.push_back({std::make_shared<const PlaneSet>(std::move(s)), rests[k]});
  }
  return std::make_shared<PolygonRegion>(std::move(domain), plane, std::move(cells),
                                         std::move(thin_all));
}

RegionPtr PolygonRegion::make(std::vector<Cell> cells, std::vector<Thin> thin) const {
  return std::make_shared<PolygonRegion>(domain_ptr(), *plane_, std::move(cells), std::move(thin));
}

Box PolygonRegion::hull() const {
  std::call_once(hull_once_, [this] {
    std::vector<Box> parts;
    detail::part_hulls(*this, parts);
    hull_ = intervote::hull(domain(), parts);
  });
  return hull_;
}

bool PolygonRegion::contains(const Point& x) const {
  if (!std::isfinite(x[plane_->first()]) || !std::isfinite(x[plane_->second()])) return false;
  const Point_2 p = detail::plane_point(*plane_, x);
  std::vector<Point_2> twins;
  plane_->twins(p, twins);
  for (const Cell& c : cells_) {
    if (!intervote::contains(domain(), c.rest, x)) continue;
    for (const Point_2& t : twins)
      if (c.shape->side(t) != CGAL::ON_NEGATIVE_SIDE) return true;
  }
  for (const Thin& t : thin_) {
    if (!intervote::contains(domain(), t.rest, x)) continue;
    for (const Point_2& q : twins)
      if (detail::meets(Seg{q, q}, Seg{t.a, t.b})) return true;
  }
  return false;
}

double PolygonRegion::measure() const {
  double m = 0;
  for (const Cell& c : cells_) {
    double v = CGAL::to_double(c.shape->area());
    for (std::size_t k = 0; k < domain().size(); ++k)
      if (k != plane_->first() && k != plane_->second()) v *= width(domain()[k], c.rest[k]);
    m += v;
  }
  return m;
}

std::size_t PolygonRegion::size() const {
  std::size_t n = thin_.size();
  for (const Cell& c : cells_)
    n += c.shape->polygons().size();
  return n;
}

Verdict PolygonRegion::classify(const Box& b) const {
  const Domain& d = domain();
  Plane::RectList rs;
  plane_->rectangles(b, rs);
  const Box rest = plane_->rest(b);
  const detail::PlaneParts box_parts = detail::plane_parts(rs);
  // Degenerate on the plane: segments or points, compared as closed sets.
  const bool flat = box_parts.full.empty();
  // Inside: all of b in one cell (a union of cells may cover b without any one doing so: then
  // boundary, which a paving bisects). Outside: no point of b's interior in any cell or part (a
  // b flat on the plane has no interior: then outside only when the closed sets are apart).
  bool meets = false;
  for (const Cell& c : cells_) {
    if (!intervote::intersects(d, rest, c.rest)) continue;
    if (flat) {
      if (intervote::inside(d, rest, c.rest) && detail::covers(*c.shape, box_parts, *plane_))
        return Verdict::inside;
      meets = meets || detail::touches(box_parts, *c.shape, *plane_);
      continue;
    }
    const Verdict v = detail::classify(rs, *c.shape);
    if (v == Verdict::inside && intervote::inside(d, rest, c.rest)) return Verdict::inside;
    meets = meets || v != Verdict::outside;
  }
  if (meets) return Verdict::boundary;
  for (const Thin& t : thin_) {
    if (!intervote::intersects(d, rest, t.rest)) continue;
    if (detail::touches(box_parts, Seg{t.a, t.b}, *plane_)) return Verdict::boundary;
  }
  return Verdict::outside;
}

}  // namespace intervote::cgal
