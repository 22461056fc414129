#include "intervote/sim/config.hpp"

#include <cmath>
#include <string>

#include "intervote/error.hpp"
#include "intervote/io/json_input.hpp"

namespace intervote::sim {

using json_in::member;
using nlohmann::json;

namespace {

constexpr int kMaxSide = 1000;

std::size_t cells(const SimConfig& c) {
  return static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height);
}

void check_range(double v, double lo, double hi, bool hi_open, const std::string& field,
                 const std::string& what) {
  if (!std::isfinite(v) || v < lo || (hi_open ? v >= hi : v > hi)) throw InputError(field, what);
}

void check_cell(const SimConfig& c, Cell cell, const std::string& field) {
  if (cell.x < 0 || cell.x >= c.width)
    throw InputError(field + ".x", "must be in [0, width) = [0, " + std::to_string(c.width) + ")");
  if (cell.y < 0 || cell.y >= c.height)
    throw InputError(field + ".y",
                     "must be in [0, height) = [0, " + std::to_string(c.height) + ")");
}

int read_side(const json& j, const std::string& field) {
  const std::uint64_t v = json_in::unsigned_integer(j, field);
  if (v < 1 || v > kMaxSide) throw InputError(field, "must be in [1, 1000]");
  return static_cast<int>(v);
}

Cell read_cell(const json& j, const std::string& field) {
  json_in::expect_object(j, field, {"x", "y"});
  if (!j.contains("x")) throw InputError(member(field, "x"), "is required");
  if (!j.contains("y")) throw InputError(member(field, "y"), "is required");
  // Range against the grid is checked by validate(), once width and height are known.
  auto coordinate = [&](const char* key) {
    const std::uint64_t v = json_in::unsigned_integer(j[key], member(field, key));
    if (v >= kMaxSide) throw InputError(member(field, key), "must be below 1000");
    return static_cast<int>(v);
  };
  return {coordinate("x"), coordinate("y")};
}

}  // namespace

std::size_t SimConfig::obstacle_count() const {
  return static_cast<std::size_t>(std::llround(obstacle_share * static_cast<double>(cells(*this))));
}

std::size_t SimConfig::free_cells() const {
  const std::size_t n = obstacle_count(), reserved = start_cell() == target_cell() ? 1 : 2;
  return cells(*this) >= n + reserved ? cells(*this) - n - reserved : 0;
}

void validate(const SimConfig& c, const std::string& field) {
  auto f = [&](const char* key) { return member(field, key); };
  if (c.width < 1 || c.width > kMaxSide) throw InputError(f("width"), "must be in [1, 1000]");
  if (c.height < 1 || c.height > kMaxSide) throw InputError(f("height"), "must be in [1, 1000]");
  if (cells(c) < 2) throw InputError(f("width"), "the grid needs at least 2 cells");
  check_range(c.obstacle_share, 0, 1, true, f("obstacle_share"), "must be in [0, 1)");
  if (c.obstacle_count() + 2 > cells(c))
    throw InputError(f("obstacle_share"), "leaves no cell for the start and the target");
  check_cell(c, c.start_cell(), f("start"));
  check_cell(c, c.target_cell(), f("target"));
  if (c.start_cell() == c.target_cell()) throw InputError(f("target"), "is the start cell");
  if (c.step_limit < 1 || c.step_limit > 1000000000)
    throw InputError(f("step_limit"), "must be in [1, 1e9]");
  if (!std::isfinite(c.speed_max) || c.speed_max <= 0)
    throw InputError(f("speed_max"), "must be a positive number");
  check_range(c.perception_radius, 0, 1000, false, f("perception_radius"), "must be in [0, 1000]");
  check_range(c.wished_speed, 0, c.speed_max, false, f("wished_speed"),
              "must be in [0, speed_max]");
  if (c.start_speed)
    check_range(*c.start_speed, 0, c.speed_max, false, f("start_speed"),
                "must be in [0, speed_max]");
  if (c.start_heading)
    check_range(*c.start_heading, 0, 360, true, f("start_heading"), "must be in [0, 360)");
  check_range(c.goal_tolerance, 0, 180, true, f("goal_tolerance"), "must be in [0, 180)");
  check_range(c.inertia_heading_tolerance, 0, 180, true, f("inertia_heading_tolerance"),
              "must be in [0, 180)");
  check_range(c.inertia_speed_tolerance, 0, c.speed_max, false, f("inertia_speed_tolerance"),
              "must be in [0, speed_max]");
  check_range(c.avoid_margin, 0, 90, true, f("avoid_margin"), "must be in [0, 90)");
}

Domain action_domain(const SimConfig& c) {
  return Domain({{"speed", 0, c.speed_max, false}, {"heading", 0, 360, true}});
}

SimConfig read_sim_config(const json& j, const std::string& field) {
  json_in::expect_object(
      j, field,
      {"width", "height", "obstacle_share", "start", "target", "step_limit", "speed_max",
       "perception_radius", "edge_as_obstacles", "wished_speed", "start_speed", "start_heading",
       "goal_tolerance", "inertia_heading_tolerance", "inertia_speed_tolerance", "avoid_margin",
       "avoid_speed"});
  SimConfig c;
  auto f = [&](const char* key) { return member(field, key); };
  auto number = [&](const char* key, double& out) {
    if (j.contains(key)) out = json_in::number(j[key], f(key));
  };
  if (j.contains("width")) c.width = read_side(j["width"], f("width"));
  if (j.contains("height")) c.height = read_side(j["height"], f("height"));
  number("obstacle_share", c.obstacle_share);
  if (j.contains("start")) c.start = read_cell(j["start"], f("start"));
  if (j.contains("target")) c.target = read_cell(j["target"], f("target"));
  if (j.contains("step_limit"))
    c.step_limit =
        static_cast<std::size_t>(json_in::unsigned_integer(j["step_limit"], f("step_limit")));
  number("speed_max", c.speed_max);
  number("perception_radius", c.perception_radius);
  if (j.contains("edge_as_obstacles"))
    c.edge_as_obstacles = json_in::boolean(j["edge_as_obstacles"], f("edge_as_obstacles"));
  number("wished_speed", c.wished_speed);
  if (j.contains("start_speed"))
    c.start_speed = json_in::number(j["start_speed"], f("start_speed"));
  if (j.contains("start_heading"))
    c.start_heading = json_in::number(j["start_heading"], f("start_heading"));
  number("goal_tolerance", c.goal_tolerance);
  number("inertia_heading_tolerance", c.inertia_heading_tolerance);
  number("inertia_speed_tolerance", c.inertia_speed_tolerance);
  number("avoid_margin", c.avoid_margin);
  if (j.contains("avoid_speed")) {
    const std::string v = json_in::string(j["avoid_speed"], f("avoid_speed"));
    if (v == "current")
      c.avoid_speed = AvoidSpeed::current;
    else if (v == "wished")
      c.avoid_speed = AvoidSpeed::wished;
    else
      throw InputError(f("avoid_speed"), "unknown value '" + v + "' (current, wished)");
  }
  validate(c, field);
  return c;
}

nlohmann::ordered_json to_json(const SimConfig& c) {
  nlohmann::ordered_json j;
  auto cell = [](Cell x) { return nlohmann::ordered_json{{"x", x.x}, {"y", x.y}}; };
  j["width"] = c.width;
  j["height"] = c.height;
  j["obstacle_share"] = c.obstacle_share;
  j["start"] = cell(c.start_cell());
  j["target"] = cell(c.target_cell());
  j["step_limit"] = c.step_limit;
  j["speed_max"] = c.speed_max;
  j["perception_radius"] = c.perception_radius;
  j["edge_as_obstacles"] = c.edge_as_obstacles;
  j["wished_speed"] = c.wished_speed;
  j["start_speed"] = c.start_speed.value_or(c.wished_speed);
  j["start_heading"] =
      c.start_heading.value_or(bearing(centre(c.start_cell()), centre(c.target_cell())));
  j["goal_tolerance"] = c.goal_tolerance;
  j["inertia_heading_tolerance"] = c.inertia_heading_tolerance;
  j["inertia_speed_tolerance"] = c.inertia_speed_tolerance;
  j["avoid_margin"] = c.avoid_margin;
  j["avoid_speed"] = c.avoid_speed == AvoidSpeed::current ? "current" : "wished";
  return j;
}

}  // namespace intervote::sim
