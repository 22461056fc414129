#include "intervote/sim/grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace intervote::sim {

namespace {
constexpr double kDegree = std::numbers::pi / 180;
}

Cell cell_of(Vec2 p) {
  return {static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
}

Vec2 centre(Cell c) {
  return {c.x + 0.5, c.y + 0.5};
}

Vec2 displacement(double speed, double heading) {
  const double h = heading * kDegree;
  return {speed * std::sin(h), speed * std::cos(h)};
}

Vec2 moved(Vec2 p, double speed, double heading) {
  const Vec2 d = displacement(speed, heading);
  return {p.x + d.x, p.y + d.y};
}

double bearing(Vec2 p, Vec2 q) {
  const double dx = q.x - p.x, dy = q.y - p.y;
  if (dx == 0 && dy == 0) return 0;
  double b = std::atan2(dx, dy) / kDegree;  // atan2(east, north): 0 north, clockwise
  if (b < 0) b += 360;
  return b >= 360 ? 0 : b;
}

double relative_bearing(double x, double y) {
  double r = std::fmod(x - y, 360.0);
  if (r > 180) r -= 360;
  if (r <= -180) r += 360;
  return r;
}

double distance(Vec2 p, Vec2 q) {
  return std::hypot(q.x - p.x, q.y - p.y);
}

double near_distance(Vec2 p, Cell c) {
  const double dx = std::max({c.x - p.x, 0.0, p.x - (c.x + 1)});
  const double dy = std::max({c.y - p.y, 0.0, p.y - (c.y + 1)});
  return std::hypot(dx, dy);
}

double far_distance(Vec2 p, Cell c) {
  const double dx = std::max(std::fabs(p.x - c.x), std::fabs(p.x - (c.x + 1)));
  const double dy = std::max(std::fabs(p.y - c.y), std::fabs(p.y - (c.y + 1)));
  return std::hypot(dx, dy);
}

bool in_closed_cell(Vec2 p, Cell c) {
  return c.x <= p.x && p.x <= c.x + 1 && c.y <= p.y && p.y <= c.y + 1;
}

}  // namespace intervote::sim
