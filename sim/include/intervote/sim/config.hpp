#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "intervote/geometry/domain.hpp"
#include "intervote/sim/grid.hpp"

namespace intervote::sim {

// Every constant of the paper's experiment (§4.3) and every one it leaves open, with the
// defaults docs/simulator.md lists. Headings are in degrees, NetLogo's way: 0 is north (+y),
// 90 east (+x), clockwise. Lengths are in patches (one cell is 1 × 1).
// The most speed an AvoidObstacle accepts: the current speed (the paper's words), or the larger
// of the current and the wished speed. Read literally, the paper's words let the interval
// methods halve the speed each time an AvoidObstacle's [0, speed] wins until the agent stops for
// good (every behaviour but GoFast then proposes speed 0); the default lets it start again.
enum class AvoidSpeed { current, wished };

// What lies beyond the grid's edge: nothing the agent sees (a move off the grid is a blocked
// step), obstacles it perceives (an AvoidObstacle per off-grid cell within its radius), or the
// grid again (a torus, NetLogo's default world: moves, perception, distances and the bearing to
// the target wrap around).
enum class Edge { invisible, obstacle, wrap };
// Where the start and the target are: opposite corners, (0, 0) and (width-1, height-1); the
// middle row, 12 cells apart around the centre; or drawn per run from the world's stream, at
// least placement_min_distance apart (centre to centre).
enum class Placement { corners, centre, random };

struct SimConfig {
  // The world: width × height unit patches, a constant share of them obstacles.
  int width = 21;
  int height = 21;
  double obstacle_share = 0.25;  // of all cells: round(share × width × height) obstacles
  // Start and target: by placement; with corners, start and target (when given) replace the
  // corner cells.
  Placement placement = Placement::corners;
  std::optional<Cell> start;
  std::optional<Cell> target;
  // Placement::random only: the least distance between the start's and the target's centres
  // (absent: kPlacementMinDistance).
  std::optional<double> placement_min_distance;
  std::size_t step_limit = 200;

  // The agent: speed in [0, speed_max], heading in [0, 360), perception within a radius of its
  // position (an obstacle is perceived when its cell's centre lies within the radius, as
  // NetLogo's in-radius).
  double speed_max = 3;
  double perception_radius = 2;
  Edge edge = Edge::invisible;
  double wished_speed = 1;              // GoFast's speed
  std::optional<double> start_speed;    // absent: the wished speed
  std::optional<double> start_heading;  // absent: toward the target

  // Angular tolerances (degrees) and the one speed tolerance, used by interval proposals; the
  // discrete methods propose the centre values.
  double goal_tolerance = 10;            // TowardGoal: heading to the target ± this
  double inertia_heading_tolerance = 5;  // Inertia: current heading ± this
  // Inertia: current speed ± this (within the domain). 0 keeps the speed at most
  // max(wished, start) speed, so moves stay within the perception radius.
  double inertia_speed_tolerance = 0;
  // AvoidObstacle's heading clears the obstacle's sector by this much on each side (a discrete
  // heading on the sector's bound would be removed by the sector's own closed restriction).
  double avoid_margin = 5;
  AvoidSpeed avoid_speed = AvoidSpeed::wished;

  // The start and target cells of a fixed placement (corners, centre); throws InputError
  // ("placement") for Placement::random, whose cells each run draws (sim/placement.hpp).
  Cell start_cell() const;
  Cell target_cell() const;
  // The number of obstacle cells, round(obstacle_share × width × height).
  std::size_t obstacle_count() const;
  // Cells neither obstacle, nor start nor target: where obstacles may move to.
  std::size_t free_cells() const;
};

// The distance between start and target that Placement::random keeps by default: the centre
// placement's, so the two differ only in where the pair lies.
inline constexpr double kPlacementMinDistance = 12;
// The centre placement's distance between start and target, in cells along the middle row.
inline constexpr int kCentreDistance = 12;

// Checks every field; throws InputError naming the first bad one ("width", "start.x", ...),
// prefixed by `field` when given ("sim.width").
void validate(const SimConfig& c, const std::string& field = "");

std::string_view to_string(Edge e);
std::string_view to_string(Placement p);

// The offset q - p, or with Edge::wrap that of q's nearest image across the edges.
Vec2 offset(const SimConfig& c, Vec2 p, Vec2 q);
// The heading from p toward the target's centre (its nearest image when the edge wraps).
double goal_bearing(const SimConfig& c, Vec2 p, Cell target);
// The largest distance between two cells' centres on this grid (across the edges with wrap).
double largest_distance(const SimConfig& c);

// The action domain: speed [0, speed_max] (linear), heading [0, 360) (circular).
Domain action_domain(const SimConfig& c);

// Reads a configuration object: every key optional (absent keys keep the defaults), unknown keys
// and bad values an InputError naming the field (e.g. "sim.width"). Cells are {"x": i, "y": j}.
SimConfig read_sim_config(const nlohmann::json& j, const std::string& field = "");
// Every field, resolved (start, target, start speed and heading written out), in the form
// read_sim_config reads.
nlohmann::ordered_json to_json(const SimConfig& c);

}  // namespace intervote::sim
