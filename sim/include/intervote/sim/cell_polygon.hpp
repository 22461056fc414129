#pragma once

#include <array>
#include <vector>

#include "intervote/sim/grid.hpp"

namespace intervote::sim {

// The moves (speed, heading) from p that end in the closed cell c, enclosed in a polygon.
//
// The set itself is not a polygon in (speed, heading): for a heading h of the obstacle's sector
// the moves that end in the cell are the speeds [in(h), out(h)] where the ray from p along h
// enters and leaves the cell, and both are quotients of sines and cosines. The polygon follows
// them with straight edges between headings of the sector: its lower edges lie below in(h) (a
// convex function of h: the chord between two headings, lowered by the largest gap a convex
// function can leave under it given its slopes at the ends) and its upper edges above out(h)
// (convex between the bearings of the cell's corners: the chord, raised to the corners' values
// on the edges that span one). Edges are refined where the gap is largest until every gap is
// at most `kCellPolygonTolerance` in speed (or 256 edges per side). Every vertex lies on a grid
// of 2^-12 degrees by 2^-20 speed (rounded outward), so that the polygon's edges lie on lines
// with exact double coefficients and the polygon goes the linear solver's exact route.
//
// Headings run from just below the sector's lower bound to just past its upper one (up to 180
// degrees wide, possibly past 360); speeds may be negative near the cell's nearest point.
struct CellPolygon {
  std::vector<std::array<double, 2>> vertices;  // {speed, heading}, counterclockwise
  double gap = 0;  // the largest distance in speed from the exact set to the polygon's boundary
};
inline constexpr double kCellPolygonTolerance = 0x1p-5;

// p outside the cell's interior.
CellPolygon cell_polygon(Vec2 p, Cell c);

}  // namespace intervote::sim
