// The sector narrowing with speed (a convex hexagon in (speed, heading), polygon_benchmark.cpp's
// coupled set) as a polygon and as linear half-spaces, and situations whose obstacles forbid
// restrictions made per obstacle: shared by linear_benchmark.cpp and scaling_benchmark.cpp.
#pragma once

#include <algorithm>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "intervote/cgal/polygon_restriction.hpp"
#include "intervote/linear/linear_restriction.hpp"
#include "paper_situation.hpp"

namespace intervote::bench {

using CoupledRing = cgal::PolygonRestriction::Ring;

// [near, 3] x the sector, widest at near + 0.3, headings unrolled from the bearing
// (counter-clockwise in (speed, heading)).
inline CoupledRing coupled_ring(const Obstacle& o) {
  const double lo = o.bearing - o.half, hi = o.bearing + o.half, near = o.near;
  return {{near, o.bearing - 0.6 * o.half}, {near + 0.3, lo}, {3, o.bearing - o.half / 2},
          {3, o.bearing + o.half / 2},      {near + 0.3, hi}, {near, o.bearing + 0.6 * o.half}};
}

inline RestrictionPtr coupled_polygon(const Obstacle& o) {
  return std::make_shared<cgal::PolygonRestriction>(
      paper_domain(), std::array<std::string, 2>{"speed", "heading"}, coupled_ring(o),
      std::vector<CoupledRing>{}, cgal::PolygonRestriction::Mode::forbid);
}

// A convex ring forbidden as linear restrictions (the edge from p to q keeps the interior on its
// left): headings read in [0, 360), so a ring through the seam is two restrictions, its copies
// one period apart.
inline std::vector<RestrictionPtr> forbid_linear(const CoupledRing& ring) {
  double lo = ring[0][1], hi = ring[0][1];
  for (const auto& v : ring) {
    lo = std::min(lo, v[1]);
    hi = std::max(hi, v[1]);
  }
  std::vector<RestrictionPtr> out;
  for (double shift : {-360.0, 0.0, 360.0}) {
    if (hi + shift <= 0 || lo + shift >= 360) continue;
    std::vector<linear::HalfSpace> halves;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const auto& p = ring[i];
      const auto& q = ring[(i + 1) % ring.size()];
      const double a = q[1] - p[1], b = -(q[0] - p[0]);
      halves.push_back({{{"speed", a}, {"heading", b}}, a * p[0] + b * (p[1] + shift)});
    }
    out.push_back(std::make_shared<linear::LinearRestriction>(
        paper_domain(), halves, linear::LinearRestriction::Mode::forbid));
  }
  return out;
}

// Each AvoidObstacle behaviour of `sits` (made with a forbid that recorded `obstacles` in order)
// restricted by what `make` gives for its obstacle.
inline void restrict_obstacles(
    std::vector<Situation>& sits, const std::vector<Obstacle>& obstacles,
    const std::function<std::vector<RestrictionPtr>(const Obstacle&)>& make) {
  std::size_t next = 0;
  for (Situation& s : sits)
    for (Behavior& b : s.behaviors)
      if (b.name.rfind("AvoidObstacle", 0) == 0) b.restrictions = make(obstacles[next++]);
}

}  // namespace intervote::bench
