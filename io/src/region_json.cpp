#include "intervote/io/region_json.hpp"

#include <algorithm>

namespace intervote {

using nlohmann::ordered_json;

namespace {

ordered_json bounds(const Domain& d, const Box& b) {
  ordered_json h = ordered_json::object();
  for (std::size_t c = 0; c < d.size(); ++c)
    h[d[c].name] = {json_number(b[c].lo), json_number(b[c].hi)};
  return h;
}

// A polygon's `rest`: only the components off its plane (the plane's two span their range).
ordered_json rest(const Domain& d, const RegionShape& s, const Box& b) {
  ordered_json h = ordered_json::object();
  for (std::size_t c = 0; c < d.size(); ++c)
    if (c != s.plane[0] && c != s.plane[1])
      h[d[c].name] = {json_number(b[c].lo), json_number(b[c].hi)};
  return h;
}

ordered_json vertex(const RegionShape::Vertex& v) {
  return {json_number(v[0]), json_number(v[1])};
}

ordered_json ring(const RegionShape::Ring& r) {
  ordered_json out = ordered_json::array();
  for (const RegionShape::Vertex& v : r)
    out.push_back(vertex(v));
  return out;
}

}  // namespace

ordered_json region_json(const Domain& d, const RegionShape& s) {
  ordered_json out{{"kind", s.kind}, {"exact", s.exact}};
  if (!s.polygons.empty() || !s.segments.empty()) {
    out["over"] = {d[s.plane[0]].name, d[s.plane[1]].name};
    ordered_json polygons = ordered_json::array();
    for (const RegionShape::Polygon& p : s.polygons) {
      ordered_json holes = ordered_json::array();
      for (const RegionShape::Ring& h : p.holes)
        holes.push_back(ring(h));
      polygons.push_back(
          {{"outer", ring(p.outer)}, {"holes", holes}, {"rest", rest(d, s, p.rest)}});
    }
    out["polygons"] = std::move(polygons);
    ordered_json segments = ordered_json::array();
    for (const RegionShape::Segment& g : s.segments)
      segments.push_back(
          {{"from", vertex(g.from)}, {"to", vertex(g.to)}, {"rest", rest(d, s, g.rest)}});
    out["segments"] = std::move(segments);
  }
  if (!s.parts.empty()) {
    ordered_json parts = ordered_json::array();
    for (const RegionShape::Part& p : s.parts) {
      ordered_json facets = ordered_json::array();
      for (const RegionShape::HalfSpace& h : p.facets) {
        ordered_json a = ordered_json::object();
        for (std::size_t k = 0; k < h.over.size(); ++k)
          if (h.a[k] != 0) a[d[h.over[k]].name] = json_number(h.a[k]);
        facets.push_back({{"a", std::move(a)}, {"le", json_number(h.b)}});
      }
      parts.push_back({{"box", bounds(d, p.box)}, {"halfspaces", std::move(facets)}});
    }
    out["parts"] = std::move(parts);
  }
  if (!s.cells.empty()) {
    // A union of boxes lists its boxes; a paving (or a kind's cell hulls) marks each cell.
    const bool boxes = s.exact && std::all_of(s.cells.begin(), s.cells.end(),
                                              [](const auto& c) { return c.inside; });
    ordered_json cells = ordered_json::array();
    for (const RegionShape::Cell& c : s.cells)
      if (boxes)
        cells.push_back(bounds(d, c.box));
      else
        cells.push_back({{"box", bounds(d, c.box)}, {"inside", c.inside}});
    out[boxes ? "boxes" : "cells"] = std::move(cells);
  }
  return out;
}

void add_regions(const Scenario& s, const Decision& d, ordered_json& out) {
  ordered_json& agenda = out.at("agenda");
  for (std::size_t i = 0; i < d.agenda.size(); ++i)
    agenda.at(i)["region"] = region_json(*s.domain, d.agenda[i].region->shape());
}

}  // namespace intervote
