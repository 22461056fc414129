#include "intervote/cgal/polygon_restriction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <CGAL/Polygon_2_algorithms.h>

#include "convex_parts.hpp"
#include "intervote/cgal/exact.hpp"
#include "intervote/error.hpp"
#include "intervote/linear/polytope_region.hpp"
#include "intervote/region/box_region.hpp"
#include "region_support.hpp"
#include "thin.hpp"

namespace intervote::cgal {

namespace {

// A polygon may span a few periods of a circular component (a heading from -10 to 370): its
// copies on the band are at most (max_periods + 3)^2 on two circles. With 64 periods there
// were hundreds, and a polygon of tiny exact coordinates took 28 s under the sanitizers (a
// fuzz_polygon timeout).
constexpr long max_periods = 4;
// How far a vertex may lie from its component's range, in widths of the component. CGAL's
// filtered predicates compute with doubles first; far larger coordinates overflow them.
constexpr double max_reach = 0x1p40;

Plane plane_of(const Domain& d, const std::array<std::string, 2>& over, const std::string& field) {
  const std::size_t a = d.index(over[0], element(member(field, "over"), 0));
  const std::size_t b = d.index(over[1], element(member(field, "over"), 1));
  if (a == b) throw InputError(member(field, "over"), "names '" + over[0] + "' twice");
  return Plane(d, std::min(a, b), std::max(a, b));
}

// A checked ring, in the plane's (first, second) order, counter-clockwise.
Polygon_2 ring(const PolygonRestriction::Ring& r, const Plane& plane, bool swap,
               const std::string& field) {
  if (r.size() < 3)
    throw InputError(field, "needs at least 3 vertices, got " + std::to_string(r.size()));
  auto too_far = [](const Component& c, double v) {
    return v < c.min - max_reach * c.width() || v > c.max + max_reach * c.width();
  };
  Polygon_2 p;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const auto& v = r[k];
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
      throw InputError(element(field, k), "coordinates must be finite numbers");
    // CGAL's filtered arithmetic fails on the smallest subnormals (a crash in its segment
    // intersection, found by fuzz_polygon): 0 or a normal double only.
    if (std::fpclassify(v[0]) == FP_SUBNORMAL || std::fpclassify(v[1]) == FP_SUBNORMAL)
      throw InputError(element(field, k),
                       "coordinates must be 0 or normal numbers (a subnormal, of magnitude below "
                       "2.2e-308, is refused)");
    const double x = swap ? v[1] : v[0], y = swap ? v[0] : v[1];
    for (const auto& [c, value] : {std::pair{&plane.x(), x}, std::pair{&plane.y(), y}})
      if (too_far(*c, value))
        throw InputError(element(field, k),
                         "lies more than 2^40 widths of '" + c->name + "' outside its range");
    if (k > 0 && v == r[k - 1]) throw InputError(element(field, k), "repeats the previous vertex");
    p.push_back(swap ? Point_2(v[1], v[0]) : Point_2(v[0], v[1]));
  }
  if (r.back() == r.front())
    throw InputError(element(field, r.size() - 1),
                     "repeats the first vertex (the ring closes by itself)");
  bool flat = true;
  for (std::size_t k = 2; k < p.size() && flat; ++k)
    flat = CGAL::collinear(p[0], p[1], p[k]);
  if (flat) throw InputError(field, "is degenerate (zero area: all vertices on one line)");
  if (!CGAL::is_simple_2(p.vertices_begin(), p.vertices_end(), Kernel()))
    throw InputError(field, "is not simple (its edges intersect)");
  if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
  return p;
}

// Integers k for which [lo + kP, hi + kP] can meet [min, max] (one more each side: the bounds
// are rounded).
std::pair<long, long> copies(const Component& c, double lo, double hi, const std::string& field) {
  if (!c.circular) return {0, 0};
  const double p = c.width();
  if (!(hi - lo <= static_cast<double>(max_periods) * p))
    throw InputError(
        field, "spans more than " + std::to_string(max_periods) + " periods of '" + c.name + "'");
  const double first = std::ceil((c.min - hi) / p) - 1, last = std::floor((c.max - lo) / p) + 1;
  return {static_cast<long>(first), static_cast<long>(last)};
}

// The set's exact bounds.
Bounds bounds_of(const Polygon_set_2& raw) {
  std::vector<Polygon_with_holes_2> polys;
  raw.polygons_with_holes(std::back_inserter(polys));
  Bounds b;
  for (const Polygon_with_holes_2& p : polys)
    b.add(exact_bounds(p.outer_boundary()));
  return b;
}

// Throws InputError on `field` when the set spans too many periods of a circular component.
void check_periods(const Plane& plane, const Polygon_set_2& raw, const std::string& field) {
  if (!plane.x().circular && !plane.y().circular) return;
  const Bounds b = bounds_of(raw);
  copies(plane.x(), b.xlo, b.xhi, field);
  copies(plane.y(), b.ylo, b.yhi, field);
}

// F on the band: the union over its copies by whole periods of their part inside the band.
std::unique_ptr<Polygon_set_2> on_band(const Plane& plane, const Polygon_set_2& raw_set,
                                       const std::string& field) {
  const Component &cx = plane.x(), &cy = plane.y();
  if (!cx.circular && !cy.circular) return std::make_unique<Polygon_set_2>(raw_set);
  std::vector<Polygon_with_holes_2> polys;
  raw_set.polygons_with_holes(std::back_inserter(polys));
  const Bounds b = bounds_of(raw_set);
  const auto [x0, x1] = copies(cx, b.xlo, b.xhi, field);
  const auto [y0, y1] = copies(cy, b.ylo, b.yhi, field);
  // The band: [min, max] on a circular axis, the set's own extent (padded) on a linear one.
  const double pad_x = 1 + std::fabs(b.xlo) + std::fabs(b.xhi);
  const double pad_y = 1 + std::fabs(b.ylo) + std::fabs(b.yhi);
  const Plane::Rect band{
      cx.circular ? Interval{cx.min, cx.max} : Interval{b.xlo - pad_x, b.xhi + pad_x},
      cy.circular ? Interval{cy.min, cy.max} : Interval{b.ylo - pad_y, b.yhi + pad_y}};
  const Polygon_2 band_polygon = Plane::polygon(band);
  const FT px = FT(cx.max) - FT(cx.min), py = FT(cy.max) - FT(cy.min);
  // One union of every copy, then one cut to the band: far cheaper than joining the copies one
  // by one (a polygon spanning many periods of two circular components has hundreds of copies).
  std::vector<Polygon_with_holes_2> moved;
  for (long i = x0; i <= x1; ++i)
    for (long j = y0; j <= y1; ++j) {
      const double dx = cx.circular ? static_cast<double>(i) * cx.width() : 0.0;
      const double dy = cy.circular ? static_cast<double>(j) * cy.width() : 0.0;
      if (!b.shifted(dx, dy).meets(Bounds{band.x.lo, band.x.hi, band.y.lo, band.y.hi})) continue;
      const Plane::Shift t{cx.circular ? FT(i) * px : FT(0), cy.circular ? FT(j) * py : FT(0), dx,
                           dy};
      for (const Polygon_with_holes_2& p : polys)
        moved.push_back(detail::shifted(p, t));
    }
  auto out = std::make_unique<Polygon_set_2>();
  out->join(moved.begin(), moved.end());
  out->intersection(band_polygon);
  return out;
}

// No box of the region can touch the set, in the band or across a seam (bounds apart).
bool apart(const BoxList& boxes, const Plane& plane, const PlaneSet& set) {
  Plane::RectList rs;
  for (const Box& b : boxes) {
    rs.clear();
    plane.rectangles(b, rs);
    for (const Plane::Rect& r : rs) {
      const Bounds rb{r.x.lo, r.x.hi, r.y.lo, r.y.hi};
      if (rb.meets(set.all())) return false;
      for (const Plane::Shift& t : plane.neighbours())
        if (rb.meets(set.all().shifted(t.ddx, t.ddy))) return false;
    }
  }
  return true;
}

// The band set with its neighbours across the seams.
std::unique_ptr<Polygon_set_2> extended(const Plane& plane, const PlaneSet& band) {
  auto out = std::make_unique<Polygon_set_2>(band.set());
  for (const Plane::Shift& t : plane.neighbours()) {
    std::vector<Polygon_with_holes_2> moved;
    for (const Polygon_with_holes_2& p : band.polygons())
      moved.push_back(detail::shifted(p, t));
    Polygon_set_2 copy;
    copy.insert(moved.begin(), moved.end());
    out->join(copy);
  }
  return out;
}

}  // namespace

namespace {

// The set of one shape: its outer ring minus its holes.
std::unique_ptr<Polygon_set_2> shape_set(const PolygonRestriction::Ring& outer,
                                         const std::vector<PolygonRestriction::Ring>& holes,
                                         const Plane& plane, bool swap, const std::string& field) {
  auto raw = std::make_unique<Polygon_set_2>(ring(outer, plane, swap, member(field, "points")));
  for (std::size_t h = 0; h < holes.size(); ++h)
    raw->difference(ring(holes[h], plane, swap, element(member(field, "holes"), h)));
  if (raw->is_empty()) throw InputError(member(field, "holes"), "cover the whole polygon");
  return raw;
}

}  // namespace

// The polygon set as given, behind a name the header can declare without CGAL.
struct PolygonRestriction::Raw {
  std::unique_ptr<Polygon_set_2> set;
};

PolygonRestriction::PolygonRestriction(std::shared_ptr<const Domain> domain,
                                       const std::array<std::string, 2>& over, const Ring& outer,
                                       const std::vector<Ring>& holes, Mode mode,
                                       const std::string& field)
    : domain_(std::move(domain)),
      plane_(std::make_shared<const Plane>(plane_of(*domain_, over, field))),
      mode_(mode) {
  const bool swap = domain_->index(over[0], field) > domain_->index(over[1], field);
  init(std::make_shared<const Raw>(Raw{shape_set(outer, holes, *plane_, swap, field)}), field);
  if (holes.empty()) {
    // The checked ring, counter-clockwise in the plane's order: its vertices are the doubles
    // given, so converting them back is exact.
    const Polygon_2 r = ring(outer, *plane_, swap, member(field, "points"));
    std::vector<std::array<double, 2>> ccw;
    for (auto v = r.vertices_begin(); v != r.vertices_end(); ++v)
      ccw.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
    if (auto parts = detail::convex_parts(*domain_, *plane_, ccw))
      convex_ = std::make_shared<const std::vector<linear::Polytope>>(std::move(*parts));
  }
}

PolygonRestriction::PolygonRestriction(std::shared_ptr<const Domain> domain,
                                       const std::array<std::string, 2>& over,
                                       const std::vector<Shape>& shapes, Mode mode,
                                       const std::string& field)
    : domain_(std::move(domain)),
      plane_(std::make_shared<const Plane>(plane_of(*domain_, over, field))),
      mode_(mode) {
  if (shapes.empty()) throw InputError(field, "has no polygon");
  const bool swap = domain_->index(over[0], field) > domain_->index(over[1], field);
  auto raw = std::make_unique<Polygon_set_2>();
  for (std::size_t k = 0; k < shapes.size(); ++k)
    raw->join(*shape_set(shapes[k].outer, shapes[k].holes, *plane_, swap, element(field, k)));
  init(std::make_shared<const Raw>(Raw{std::move(raw)}), element(field, 0));
}

void PolygonRestriction::init(std::shared_ptr<const Raw> raw, const std::string& field) {
  check_periods(*plane_, *raw->set, member(field, "points"));  // its errors now, not at first use
  raw_ = std::move(raw);
  field_ = member(field, "points");
}

const PlaneSet& PolygonRestriction::band() const {
  std::call_once(built_, [this] {
    band_ = std::make_shared<const PlaneSet>(on_band(*plane_, *raw_->set, field_));
    extended_ = plane_->neighbours().empty()
                    ? band_
                    : std::make_shared<const PlaneSet>(extended(*plane_, *band_));
  });
  return *band_;
}

const PlaneSet& PolygonRestriction::extended_set() const {
  band();
  return *extended_;
}

RegionPtr PolygonRestriction::apply(const RegionPtr& region) const {
  if (region->empty()) return region;
  const auto* polytopes = dynamic_cast<const linear::PolytopeRegion*>(region.get());
  if (convex_) {
    // A rectangle: the box restriction it is (any region kind has the box algebra).
    if (convex_->size() == 1 && convex_->front().is_box())
      return mode_ == Mode::keep ? region->keep(convex_->front().box)
                                 : region->forbid(convex_->front().box);
    std::vector<linear::Polytope> parts;
    if (const BoxList* boxes = region->as_boxes())
      parts = linear::PolytopeRegion::parts_of(as_span(*boxes));
    else if (polytopes)
      parts = polytopes->parts();
    // A part flat on a circle's seam meets the convex parts on both sides of it, each written
    // for its own reading of the seam's point, and a part peeled by one keeps facets the other
    // cannot read (fuzz_polygon, seed 4343): the polygon set, which glues the seam, decides it.
    const bool on_seam = std::any_of(parts.begin(), parts.end(), [&](const linear::Polytope& p) {
      for (std::size_t c : {plane_->first(), plane_->second()}) {
        const Component& comp = (*domain_)[c];
        const Interval& v = p.box[c];
        if (comp.circular && v.degenerate() && (v.lo == comp.min || v.lo == comp.max)) return true;
      }
      return false;
    });
    if ((region->as_boxes() || polytopes) && !on_seam)
      return mode_ == Mode::keep ? linear::PolytopeRegion::keep_any(domain_, parts, *convex_)
                                 : linear::PolytopeRegion::forbid_all(domain_, parts, *convex_);
  }
  if (polytopes) {
    // Convex polytopes over this plane are exact polygon sets too.
    if (const auto p = PolygonRegion::from_polytopes(domain_, *plane_, polytopes->parts()))
      return mode_ == Mode::keep ? p->keep_set(band()) : p->forbid_set(band());
  }
  if (const BoxList* boxes = region->as_boxes()) {
    // Boxes the set leaves alone or removes whole, told without a Boolean operation (exact):
    // forbid keeps A when R misses A's interior and removes A inside R; keep keeps A inside F.
    bool all_inside = true, all_outside = true, flat = false;
    Plane::RectList rs;
    for (const Box& b : *boxes) {
      rs.clear();
      plane_->rectangles(b, rs);
      for (const Plane::Rect& r : rs) {
        if (r.degenerate()) {
          flat = true;
          continue;
        }
        const Verdict v = detail::classify(r, band());
        all_inside = all_inside && v == Verdict::inside;
        all_outside = all_outside && v == Verdict::outside;
      }
    }
    if (!flat) {
      if (mode_ == Mode::forbid && all_outside) return region;
      if (mode_ == Mode::forbid && all_inside)
        return std::make_shared<BoxRegion>(domain_, BoxList{});
      if (mode_ == Mode::keep && all_inside) return region;
      if (mode_ == Mode::keep && all_outside && apart(*boxes, *plane_, band()))
        return std::make_shared<BoxRegion>(domain_, BoxList{});
    }
    const auto polygons = PolygonRegion::from_boxes(domain_, *plane_, as_span(*boxes));
    return mode_ == Mode::keep ? polygons->keep_set(band()) : polygons->forbid_set(band());
  }
  if (const auto* p = dynamic_cast<const PolygonRegion*>(region.get()))
    if (p->plane().first() == plane_->first() && p->plane().second() == plane_->second())
      return mode_ == Mode::keep ? p->keep_set(band()) : p->forbid_set(band());
  return region->constrain(shared_from_this());
}

bool PolygonRestriction::admits(const Point& x) const {
  const CGAL::Oriented_side s = extended_set().side(detail::plane_point(*plane_, x));
  // keep: x ∈ F (closed); forbid: x outside the interior of R.
  return mode_ == Mode::keep ? s != CGAL::ON_NEGATIVE_SIDE : s != CGAL::ON_POSITIVE_SIDE;
}

Verdict PolygonRestriction::classify(const Box& b) const {
  Plane::RectList rs;
  plane_->rectangles(b, rs);
  const detail::PlaneParts parts = detail::plane_parts(rs);
  const bool keep = mode_ == Mode::keep;
  if (!parts.full.empty()) {
    // keep: cl(F) = F. forbid: cl(F) is the complement of R's interior, so b lies in it when
    // b's interior misses R, and b's interior misses it when b ⊂ R.
    const Verdict v = detail::classify(rs, band());
    if (keep || v == Verdict::boundary) return v;
    return v == Verdict::inside ? Verdict::outside : Verdict::inside;
  }
  // A degenerate box (a segment or a point of the plane).
  bool all_in = true, none_in = true;
  std::vector<detail::Seg> pieces;
  for (const detail::Seg& s : parts.flat) {
    if (keep) {
      pieces.clear();
      detail::clip_out(s, band(), *plane_, pieces);
      all_in = all_in && pieces.empty();
      pieces.clear();
      detail::clip_in(s, band(), *plane_, pieces);
      none_in = none_in && pieces.empty();
    } else {
      const detail::InteriorMeet m = detail::interior_meet(s, extended_set());
      all_in = all_in && !m.some;
      none_in = none_in && m.all;
    }
  }
  if (all_in) return Verdict::inside;
  return none_in ? Verdict::outside : Verdict::boundary;
}

double PolygonRestriction::clearance(const Domain&, const Point& x) const {
  if (!admits(x)) return 0.0;
  const Component &cx = plane_->x(), &cy = plane_->y();
  const double px = CGAL::to_double(detail::plane_point(*plane_, x).x());
  const double py = CGAL::to_double(detail::plane_point(*plane_, x).y());
  const double wx = cx.width(), wy = cy.width();
  // The extended set reaches half a period past the band on each side, so the nearest point
  // is found in the right copy. Its outer ends (the band's edge one period away) are cuts, not
  // boundaries of the set: skipped for keep, where the distance is to the complement of F.
  auto cut = [&](const Point_2& a, const Point_2& b) {
    auto outer = [](const Component& c, const FT& v) {
      return c.circular &&
             (v == FT(c.min) - (FT(c.max) - FT(c.min)) || v == FT(c.max) + (FT(c.max) - FT(c.min)));
    };
    return (a.x() == b.x() && outer(cx, a.x())) || (a.y() == b.y() && outer(cy, a.y()));
  };
  double best = std::numeric_limits<double>::infinity();
  auto visit = [&](const Polygon_2& ring) {
    for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e) {
      if (mode_ == Mode::keep && cut(e->source(), e->target())) continue;
      const double ax = CGAL::to_double(e->source().x()) / wx;
      const double ay = CGAL::to_double(e->source().y()) / wy;
      const double vx = CGAL::to_double(e->target().x()) / wx - ax;
      const double vy = CGAL::to_double(e->target().y()) / wy - ay;
      const double ux = px / wx - ax, uy = py / wy - ay;
      const double t = std::clamp((ux * vx + uy * vy) / (vx * vx + vy * vy), 0.0, 1.0);
      best = std::min(best, std::hypot(ux - t * vx, uy - t * vy));
    }
  };
  for (const Polygon_with_holes_2& p : extended_set().polygons()) {
    visit(p.outer_boundary());
    for (const Polygon_2& h : p.holes())
      visit(h);
  }
  return best;
}

double PolygonRestriction::violation(const Domain& d, const Point& x) const {
  return probed_violation(*this, d, x);
}

}  // namespace intervote::cgal
