// The paper's AvoidObstacle box (paper_situation.hpp's sector_box) as an exact CGAL polygon:
// the same set, through intervote::cgal.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "intervote/cgal/polygon_restriction.hpp"
#include "paper_situation.hpp"

namespace intervote::bench {

// Headings as polygon coordinates unrolled from the bearing: the restriction maps them.
inline RestrictionPtr sector_polygon(const Obstacle& o) {
  using cgal::PolygonRestriction;
  const double lo = o.bearing - o.half, hi = o.bearing + o.half;
  return std::make_shared<PolygonRestriction>(
      paper_domain(), std::array<std::string, 2>{"speed", "heading"},
      PolygonRestriction::Ring{{o.near, lo}, {kMaxSpeed, lo}, {kMaxSpeed, hi}, {o.near, hi}},
      std::vector<PolygonRestriction::Ring>{}, PolygonRestriction::Mode::forbid);
}

}  // namespace intervote::bench
