#pragma once

#include <cstddef>
#include <optional>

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

struct SimConfig {
  // The world: width × height unit patches, a constant share of them obstacles.
  int width = 21;
  int height = 21;
  double obstacle_share = 0.25;  // of all cells: round(share × width × height) obstacles
  // Start and target cells; absent: opposite corners, (0, 0) and (width-1, height-1).
  std::optional<Cell> start;
  std::optional<Cell> target;
  std::size_t step_limit = 200;

  // The agent: speed in [0, speed_max], heading in [0, 360), perception within a radius of its
  // position (an obstacle is perceived when its cell's centre lies within the radius, as
  // NetLogo's in-radius).
  double speed_max = 3;
  double perception_radius = 2;
  // Cells off the grid within the radius are perceived as obstacles (an AvoidObstacle each).
  // Off: the edge is invisible and a move off the grid is a blocked step.
  bool edge_as_obstacles = false;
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

  // Resolved start and target cells.
  Cell start_cell() const { return start.value_or(Cell{0, 0}); }
  Cell target_cell() const { return target.value_or(Cell{width - 1, height - 1}); }
  // The number of obstacle cells, round(obstacle_share × width × height).
  std::size_t obstacle_count() const;
  // Cells neither obstacle, nor start nor target: where obstacles may move to.
  std::size_t free_cells() const;
};

// Checks every field; throws InputError naming the first bad one ("width", "start.x", ...),
// prefixed by `field` when given ("sim.width").
void validate(const SimConfig& c, const std::string& field = "");

// The action domain: speed [0, speed_max] (linear), heading [0, 360) (circular).
Domain action_domain(const SimConfig& c);

// Reads a configuration object: every key optional (absent keys keep the defaults), unknown keys
// and bad values an InputError naming the field (e.g. "sim.width"). Cells are {"x": i, "y": j}.
SimConfig read_sim_config(const nlohmann::json& j, const std::string& field = "");
// Every field, resolved (start, target, start speed and heading written out), in the form
// read_sim_config reads.
nlohmann::ordered_json to_json(const SimConfig& c);

}  // namespace intervote::sim
