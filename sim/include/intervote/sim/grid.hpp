#pragma once

namespace intervote::sim {

// A unit patch of the grid: cell (x, y) covers [x, x+1) × [y, y+1).
struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

// A continuous position on the grid, in patches.
struct Vec2 {
  double x = 0;
  double y = 0;
};

// The cell holding p.
Cell cell_of(Vec2 p);
Vec2 centre(Cell c);
// The move of `speed` along `heading` (degrees; 0 north (+y), 90 east (+x), clockwise).
Vec2 displacement(double speed, double heading);
Vec2 moved(Vec2 p, double speed, double heading);
// The heading from p toward q, in [0, 360); 0 when p == q.
double bearing(Vec2 p, Vec2 q);
// Heading x seen from heading y: x - y in (-180, 180] (degrees).
double relative_bearing(double x, double y);
double distance(Vec2 p, Vec2 q);
// Distance from p to the nearest and to the farthest point of the closed cell c.
double near_distance(Vec2 p, Cell c);
double far_distance(Vec2 p, Cell c);
// Whether p lies in the closed cell [x, x+1] × [y, y+1].
bool in_closed_cell(Vec2 p, Cell c);

}  // namespace intervote::sim
