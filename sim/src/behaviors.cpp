#include "intervote/sim/behaviors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "intervote/restriction/box_restriction.hpp"
#include "intervote/sim/config.hpp"
#include "intervote/sim/method.hpp"

namespace intervote::sim {

namespace {

double wrap360(double x) {
  double r = std::fmod(x, 360.0);
  if (r < 0) r += 360;
  return r >= 360 ? 0 : r;
}

Alternative alternative(Interval speed, Interval heading, bool any_heading = false) {
  Alternative a;
  a.box = Box{speed, heading};
  a.indifferent = Flags{false, any_heading};
  return a;
}

Interval point(double v) {
  return {v, v};
}

}  // namespace

ObstacleView view_obstacle(Vec2 p, Cell c) {
  ObstacleView v;
  v.cell = c;
  v.near = near_distance(p, c);
  v.far = far_distance(p, c);
  // The cell is convex and p outside its interior, so the bearings to its corners, taken
  // relative to the bearing of its centre, span the sector (less than 180 degrees, 180 when p
  // lies on a side).
  const double b = bearing(p, centre(c));
  double lo = 0, hi = 0;
  for (int dx = 0; dx <= 1; ++dx) {
    for (int dy = 0; dy <= 1; ++dy) {
      const Vec2 corner{static_cast<double>(c.x + dx), static_cast<double>(c.y + dy)};
      if (corner.x == p.x && corner.y == p.y) continue;  // p on a corner: no bearing
      const double r = relative_bearing(bearing(p, corner), b);
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
  }
  v.sector_lo = wrap360(b + lo);
  v.sector_hi = v.sector_lo + (hi - lo);
  return v;
}

RestrictionPtr avoid_box_restriction(const std::shared_ptr<const Domain>& domain,
                                     const ObstacleView& view) {
  const Component& speed = (*domain)[0];
  if (view.near > speed.max) return nullptr;
  Box box{Interval{view.near, speed.max},
          make_interval((*domain)[1], view.sector_lo, view.sector_hi, false, "heading")};
  return std::make_shared<BoxRestriction>(domain, std::move(box), BoxRestriction::Mode::forbid);
}

std::vector<std::string> priority_order() {
  return {std::string(kAvoidObstacle), std::string(kTowardGoal), std::string(kInertia),
          std::string(kGoFast)};
}

std::vector<Behavior> make_behaviors(const SimConfig& config, const Method& method,
                                     const std::shared_ptr<const Domain>& domain,
                                     const AgentState& agent, Cell target,
                                     std::span<const Cell> perceived) {
  const Component& speed = (*domain)[0];
  const Component& heading = (*domain)[1];
  const bool discrete = method.options.alternatives == AlternativeForm::discrete;
  const double s = agent.speed, h = wrap360(agent.heading);
  auto arc = [&](double lo, double hi) { return make_interval(heading, lo, hi, false, "heading"); };

  std::vector<Behavior> out;
  out.reserve(3 + perceived.size());
  // GoFast: the wished speed, whatever the heading.
  out.push_back(
      {std::string(kGoFast), {alternative(point(config.wished_speed), whole(heading), true)}, {}});
  // TowardGoal: the heading to the target, at the current speed.
  const double goal = bearing(agent.position, centre(target));
  out.push_back({std::string(kTowardGoal),
                 {alternative(point(s), discrete ? point(goal)
                                                 : arc(goal - config.goal_tolerance,
                                                       goal + config.goal_tolerance))},
                 {}});
  // Inertia: keep the current speed and heading.
  if (discrete) {
    out.push_back({std::string(kInertia), {alternative(point(s), point(h))}, {}});
  } else {
    const double ds = config.inertia_speed_tolerance, dh = config.inertia_heading_tolerance;
    out.push_back({std::string(kInertia),
                   {alternative({std::max(speed.min, s - ds), std::min(speed.max, s + ds)},
                                arc(h - dh, h + dh))},
                   {}});
  }
  // One AvoidObstacle per perceived obstacle: at most the current speed, a heading clear of the
  // obstacle, and a restriction against the moves that reach it.
  const double cap =
      config.avoid_speed == AvoidSpeed::current ? s : std::max(s, config.wished_speed);
  for (const Cell& c : perceived) {
    const ObstacleView v = view_obstacle(agent.position, c);
    Behavior b;
    b.name =
        std::string(kAvoidObstacle) + "(" + std::to_string(c.x) + "," + std::to_string(c.y) + ")";
    const double left = wrap360(v.sector_lo - config.avoid_margin);
    const double right = wrap360(v.sector_hi + config.avoid_margin);
    if (!discrete) {
      const double clear_lo = v.sector_hi + config.avoid_margin;
      b.proposals.push_back(
          alternative({0, cap}, arc(clear_lo, v.sector_lo - config.avoid_margin + 360)));
    } else if (method.avoid == AvoidProposals::bounds) {
      b.proposals.push_back(alternative(point(cap), point(left)));
      b.proposals.push_back(alternative(point(cap), point(right)));
    } else {  // the bound nearer the current heading (the left one on a tie)
      const bool right_nearer = distance(heading, right, h) < distance(heading, left, h);
      b.proposals.push_back(alternative(point(cap), point(right_nearer ? right : left)));
    }
    RestrictionPtr r;
    switch (method.restriction) {
      case RestrictionForm::box:
        r = avoid_box_restriction(domain, v);
        break;
      case RestrictionForm::polygon:
        r = avoid_polygon_restriction(domain, agent.position, c);
        break;
      case RestrictionForm::exact:
        r = avoid_exact_restriction(domain, agent.position, c);
        break;
    }
    if (r) b.restrictions.push_back(std::move(r));
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace intervote::sim
