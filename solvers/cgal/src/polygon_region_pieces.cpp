// Connected pieces and cells of a polygon region, in canonical order.

#include <algorithm>

#include "intervote/cgal/exact.hpp"
#include "intervote/region/connected.hpp"
#include "region_support.hpp"
#include "thin.hpp"

namespace intervote::cgal {

using detail::Seg;

namespace {

// One polygon with holes of a cell, or one thin part.
struct Atom {
  std::size_t cell;   // index into the cells, or npos for a thin part
  std::size_t index;  // polygon of the cell, or thin part
};
constexpr std::size_t npos = static_cast<std::size_t>(-1);

void atoms_of(const PolygonRegion& r, std::vector<Atom>& out) {
  const auto& cells = r.polygon_cells();
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (std::size_t k = 0; k < cells[c].shape->polygons().size(); ++k)
      out.push_back({c, k});
  for (std::size_t t = 0; t < r.thin_parts().size(); ++t)
    out.push_back({npos, t});
}

const Box& rest_of(const PolygonRegion& r, const Atom& a) {
  return a.cell == npos ? r.thin_parts()[a.index].rest : r.polygon_cells()[a.cell].rest;
}

// Whether the closed sets of two atoms share a point, in the band or across a seam.
bool touch(const PolygonRegion& r, const Atom& u, const Atom& v) {
  if (!intersects(r.domain(), rest_of(r, u), rest_of(r, v))) return false;
  const Plane& plane = r.plane();
  if (u.cell == npos && v.cell == npos) {
    const auto& s = r.thin_parts()[u.index];
    const auto& t = r.thin_parts()[v.index];
    return detail::touches(Seg{s.a, s.b}, Seg{t.a, t.b}, plane);
  }
  if (u.cell == npos) return touch(r, v, u);
  const PlaneSet& a = *r.polygon_cells()[u.cell].shape;
  const Polygon_with_holes_2& pa = a.polygons()[u.index];
  const Bounds& ba = a.bounds()[u.index];
  auto with = [&](const Plane::Shift* t) {
    if (v.cell == npos) {
      const auto& s = r.thin_parts()[v.index];
      // The segment moved the other way is the polygon moved by t.
      if (!t) return detail::meets(Seg{s.a, s.b}, pa, ba, nullptr);
      const Plane::Shift back{-t->dx, -t->dy, -t->ddx, -t->ddy};
      return detail::meets(Seg{s.a, s.b}, pa, ba, &back);
    }
    const PlaneSet& b = *r.polygon_cells()[v.cell].shape;
    return detail::meets(pa, ba, b.polygons()[v.index], b.bounds()[v.index], t);
  };
  if (with(nullptr)) return true;
  for (const Plane::Shift& t : plane.neighbours())
    if (with(&t)) return true;
  return false;
}

// The region made of some atoms (a cell whose polygons all take part keeps its polygon set).
RegionPtr region_of(const PolygonRegion& r, const std::vector<Atom>& atoms) {
  const auto& cells = r.polygon_cells();
  std::vector<PolygonRegion::Cell> out_cells;
  std::vector<PolygonRegion::Thin> out_thin;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    std::vector<Polygon_with_holes_2> polys;
    for (const Atom& a : atoms)
      if (a.cell == c) polys.push_back(cells[c].shape->polygons()[a.index]);
    if (polys.empty()) continue;
    if (polys.size() == cells[c].shape->polygons().size()) {
      out_cells.push_back(cells[c]);
    } else {
      // Polygons of one polygon set have disjoint interiors and share no edge: insert them.
      out_cells.push_back(
          {std::make_shared<const PlaneSet>(PlaneSet::from_disjoint(std::move(polys))),
           cells[c].rest});
    }
  }
  for (const Atom& a : atoms)
    if (a.cell == npos) out_thin.push_back(r.thin_parts()[a.index]);
  return std::make_shared<PolygonRegion>(r.domain_ptr(), r.plane(), std::move(out_cells),
                                         std::move(out_thin));
}

RegionList in_canonical_order(RegionList list) {
  std::vector<std::pair<Box, RegionPtr>> keyed;
  keyed.reserve(list.size());
  for (RegionPtr& p : list)
    keyed.emplace_back(p->hull(), std::move(p));
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return canonical_less(a.first, b.first); });
  RegionList out;
  out.reserve(keyed.size());
  for (auto& k : keyed)
    out.push_back(std::move(k.second));
  return out;
}

}  // namespace

RegionList PolygonRegion::pieces() const {
  std::vector<Atom> atoms;
  atoms_of(*this, atoms);
  if (atoms.empty()) return {};
  if (atoms.size() == 1)
    if (RegionPtr self = shared_self()) return {self};
  // Closed parts that share a point are one piece, as BoxRegion does for boxes; only parts
  // whose hulls meet are compared exactly (part_hulls lists them in the order of the atoms).
  std::vector<Box> hulls;
  detail::part_hulls(*this, hulls);
  const auto groups = connected_groups(domain(), hulls, [&](std::size_t i, std::size_t j) {
    return touch(*this, atoms[i], atoms[j]);
  });
  if (groups.size() == 1)
    if (RegionPtr self = shared_self()) return {self};
  std::vector<std::vector<Atom>> members;
  for (const auto& g : groups) {
    members.emplace_back();
    for (std::size_t i : g)
      members.back().push_back(atoms[i]);
  }
  RegionList out;
  out.reserve(members.size());
  for (const auto& m : members)
    out.push_back(region_of(*this, m));
  return in_canonical_order(std::move(out));
}

RegionList PolygonRegion::cells() const {
  std::vector<Atom> atoms;
  atoms_of(*this, atoms);
  if (atoms.size() == 1)
    if (RegionPtr self = shared_self()) return {self};
  RegionList out;
  out.reserve(atoms.size());
  for (const Atom& a : atoms)
    out.push_back(region_of(*this, {a}));
  return in_canonical_order(std::move(out));
}

}  // namespace intervote::cgal
