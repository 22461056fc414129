#include "plane_shapes.hpp"

#include <algorithm>

namespace intervote::draw::detail {

namespace {

// Whether a box is narrower than its component on some component off the plane.
bool depends_off_plane(const PlaneView& view, const Domain& d, const Box& b) {
  for (std::size_t c = 0; c < d.size(); ++c)
    if (c != view.u() && c != view.v() && width(d[c], b[c]) < d[c].width()) return true;
  return false;
}

// Keeps the part of a convex ring where a·(u, v) <= b (Sutherland–Hodgman, one edge).
UVRing clip(const UVRing& ring, double au, double av, double b) {
  UVRing out;
  const auto side = [&](const UV& p) { return au * p[0] + av * p[1] - b; };
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const UV& p = ring[k];
    const UV& q = ring[(k + 1) % ring.size()];
    const double sp = side(p), sq = side(q);
    if (sp <= 0) out.push_back(p);
    if ((sp < 0 && sq > 0) || (sp > 0 && sq < 0)) {
      const double t = sp / (sp - sq);
      out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
    }
  }
  return out;
}

}  // namespace

PlaneShape plane_shape(const PlaneView& view, const Domain& d, const RegionShape& s) {
  PlaneShape out;
  out.projected = !s.exact;
  for (const RegionShape::Cell& c : s.cells) {
    for (UVRing& r : view.rings(c.box))
      out.rings.push_back(std::move(r));
    out.projected = out.projected || depends_off_plane(view, d, c.box);
  }
  for (const RegionShape::Part& p : s.parts) {
    out.projected = out.projected || depends_off_plane(view, d, p.box);
    for (UVRing ring : view.rings(p.box)) {
      for (const RegionShape::HalfSpace& h : p.facets) {
        double au = 0, av = 0;
        bool off = false;
        for (std::size_t k = 0; k < h.over.size(); ++k) {
          if (h.over[k] == view.u())
            au = h.a[k];
          else if (h.over[k] == view.v())
            av = h.a[k];
          else if (h.a[k] != 0)
            off = true;
        }
        // A facet over a component off the plane does not cut the projection exactly: left
        // out, the drawing is the outer projection.
        if (off) {
          out.projected = true;
          continue;
        }
        ring = clip(ring, au, av, h.b);
      }
      if (!ring.empty()) out.rings.push_back(std::move(ring));
    }
  }
  const bool same_plane = (s.plane[0] == view.u() && s.plane[1] == view.v()) ||
                          (s.plane[0] == view.v() && s.plane[1] == view.u());
  const bool swap = s.plane[0] != view.u();
  const auto uv = [&](const RegionShape::Vertex& x) {
    return swap ? UV{x[1], x[0]} : UV{x[0], x[1]};
  };
  for (const RegionShape::Polygon& p : s.polygons) {
    out.projected = out.projected || depends_off_plane(view, d, p.rest);
    if (!same_plane) {  // a polygon over another plane: its bounding box on the drawn one
      out.projected = true;
      Box b = p.rest;
      for (int axis = 0; axis < 2; ++axis) {
        double lo = p.outer.front()[axis], hi = lo;
        for (const auto& x : p.outer)
          lo = std::min(lo, x[axis]), hi = std::max(hi, x[axis]);
        b[s.plane[axis]] = {lo, hi};
      }
      for (UVRing& r : view.rings(b))
        out.rings.push_back(std::move(r));
      continue;
    }
    UVRing ring;
    for (const auto& x : p.outer)
      ring.push_back(uv(x));
    out.rings.push_back(std::move(ring));
    for (const auto& h : p.holes) {
      UVRing hole;
      for (const auto& x : h)
        hole.push_back(uv(x));
      out.rings.push_back(std::move(hole));
    }
  }
  for (const RegionShape::Segment& g : s.segments) {
    out.projected = out.projected || !same_plane || depends_off_plane(view, d, g.rest);
    if (same_plane) out.rings.push_back({uv(g.from), uv(g.to)});
  }
  return out;
}

}  // namespace intervote::draw::detail
