#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/geometry/interval.hpp"
#include "intervote/pipeline/behavior.hpp"
#include "intervote/sim/grid.hpp"

namespace intervote::sim {

struct SimConfig;
struct Method;

// What the agent knows of itself when it decides: where it is and its current action.
struct AgentState {
  Vec2 position;
  double speed = 0;
  double heading = 0;
};

// A perceived obstacle as the agent sees it: the heading sector its cell covers (the arc of the
// bearings to its corners, [lo, hi] in degrees, hi possibly past 360) and the distances from the
// agent to its nearest and farthest points.
struct ObstacleView {
  Cell cell;
  double near = 0;
  double far = 0;
  double sector_lo = 0;
  double sector_hi = 0;
};
// The view of cell c from p (p outside the cell's interior).
ObstacleView view_obstacle(Vec2 p, Cell c);

// The behaviours' names; each AvoidObstacle is followed by its cell: "AvoidObstacle(3,4)".
inline constexpr std::string_view kGoFast = "GoFast";
inline constexpr std::string_view kTowardGoal = "TowardGoal";
inline constexpr std::string_view kInertia = "Inertia";
inline constexpr std::string_view kAvoidObstacle = "AvoidObstacle";
// The order the priority baseline ranks them in: avoidance over goal over inertia over speed.
std::vector<std::string> priority_order();

// The behaviours of one step (§4.1), in this order: GoFast, TowardGoal, Inertia, then one
// AvoidObstacle per perceived obstacle (in the order given). Each proposes in the form the
// method asks for (discrete values when method.options.alternatives is discrete, intervals
// otherwise; both bounds of each obstacle for AvoidProposals::bounds); every AvoidObstacle
// restricts with the method's restriction form.
std::vector<Behavior> make_behaviors(const SimConfig& config, const Method& method,
                                     const std::shared_ptr<const Domain>& domain,
                                     const AgentState& agent, Cell target,
                                     std::span<const Cell> perceived);

// AvoidObstacle's box restriction: forbid heading in the sector × speed in [near, speed_max]
// (every move that reaches the cell or passes over it). Nothing when near > speed_max.
RestrictionPtr avoid_box_restriction(const std::shared_ptr<const Domain>& domain,
                                     const ObstacleView& view);
// The exact one: forbid the (speed, heading) whose move from p ends in the closed cell c,
// a certified nonlinear restriction of intervote::nlopt. Throws InputError("restriction", ...)
// in a build without it.
RestrictionPtr avoid_exact_restriction(const std::shared_ptr<const Domain>& domain, Vec2 p, Cell c);
// Whether this build has the exact restriction (intervote::nlopt).
bool exact_restriction_available();
// The polygon one: forbid a polygon holding every (speed, heading) whose move from p ends in
// the closed cell c (cell_polygon.hpp: at most kCellPolygonTolerance of speed more), exact in
// intervote::cgal. Nothing when the cell is out of reach. Throws InputError("restriction", ...)
// in a build without it.
RestrictionPtr avoid_polygon_restriction(const std::shared_ptr<const Domain>& domain, Vec2 p,
                                         Cell c);
// Whether this build has the polygon restriction (intervote::cgal).
bool polygon_restriction_available();

}  // namespace intervote::sim
