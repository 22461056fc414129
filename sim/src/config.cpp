#include "intervote/sim/config.hpp"

#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>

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

// One of a few names; an InputError listing them otherwise.
template <class E>
E read_choice(const json& j, const std::string& field,
              std::initializer_list<std::pair<const char*, E>> choices) {
  const std::string v = json_in::string(j, field);
  std::string names;
  for (const auto& [name, value] : choices) {
    if (v == name) return value;
    names += (names.empty() ? "" : ", ") + std::string(name);
  }
  throw InputError(field, "unknown value '" + v + "' (" + names + ")");
}

}  // namespace

Cell SimConfig::start_cell() const {
  switch (placement) {
    case Placement::corners:
      return start.value_or(Cell{0, 0});
    case Placement::centre:
      return {(width - 1) / 2 - kCentreDistance / 2, (height - 1) / 2};
    case Placement::random:
      break;
  }
  throw InputError("placement", "random: each run draws its start (sim/placement.hpp)");
}

Cell SimConfig::target_cell() const {
  switch (placement) {
    case Placement::corners:
      return target.value_or(Cell{width - 1, height - 1});
    case Placement::centre:
      return {(width - 1) / 2 - kCentreDistance / 2 + kCentreDistance, (height - 1) / 2};
    case Placement::random:
      break;
  }
  throw InputError("placement", "random: each run draws its target (sim/placement.hpp)");
}

std::size_t SimConfig::obstacle_count() const {
  return static_cast<std::size_t>(std::llround(obstacle_share * static_cast<double>(cells(*this))));
}

std::size_t SimConfig::free_cells() const {
  const std::size_t n = obstacle_count(),
                    reserved =
                        placement != Placement::random && start_cell() == target_cell() ? 1 : 2;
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
  if (c.placement != Placement::corners) {
    const char* name = c.placement == Placement::centre ? "centre" : "random";
    if (c.start)
      throw InputError(f("start"), std::string("not with placement ") + name +
                                       ", which places the start (use placement corners)");
    if (c.target)
      throw InputError(f("target"), std::string("not with placement ") + name +
                                        ", which places the target (use placement corners)");
  }
  if (c.placement == Placement::centre && c.width < kCentreDistance + 1)
    throw InputError(f("placement"),
                     "centre puts start and target " + std::to_string(kCentreDistance) +
                         " cells apart: needs width >= " + std::to_string(kCentreDistance + 1));
  if (c.placement_min_distance && c.placement != Placement::random)
    throw InputError(f("placement_min_distance"), "only with placement random");
  if (c.placement == Placement::random) {
    const double d = c.placement_min_distance.value_or(kPlacementMinDistance),
                 most = largest_distance(c);
    if (!(d >= 0 && d <= most))
      throw InputError(c.placement_min_distance ? f("placement_min_distance") : f("placement"),
                       "the least distance between start and target (" + std::to_string(d) +
                           ") must be in [0, " + std::to_string(most) +
                           "], the largest distance between two cells' centres of this grid");
  } else {
    check_cell(c, c.start_cell(), f("start"));
    check_cell(c, c.target_cell(), f("target"));
    if (c.start_cell() == c.target_cell()) throw InputError(f("target"), "is the start cell");
  }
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

double largest_distance(const SimConfig& c) {
  if (c.edge == Edge::wrap) return std::hypot(c.width / 2, c.height / 2);
  return std::hypot(c.width - 1, c.height - 1);
}

Vec2 offset(const SimConfig& c, Vec2 p, Vec2 q) {
  Vec2 d{q.x - p.x, q.y - p.y};
  if (c.edge == Edge::wrap) {
    // The nearest image: at most half the grid along each axis.
    const double w = c.width, h = c.height;
    d.x -= w * std::round(d.x / w);
    d.y -= h * std::round(d.y / h);
  }
  return d;
}

double goal_bearing(const SimConfig& c, Vec2 p, Cell target) {
  const Vec2 d = offset(c, p, centre(target));
  return bearing(p, {p.x + d.x, p.y + d.y});
}

std::string_view to_string(Edge e) {
  switch (e) {
    case Edge::invisible:
      return "invisible";
    case Edge::obstacle:
      return "obstacle";
    case Edge::wrap:
      return "wrap";
  }
  return "?";
}

std::string_view to_string(Placement p) {
  switch (p) {
    case Placement::corners:
      return "corners";
    case Placement::centre:
      return "centre";
    case Placement::random:
      return "random";
  }
  return "?";
}

Domain action_domain(const SimConfig& c) {
  return Domain({{"speed", 0, c.speed_max, false}, {"heading", 0, 360, true}});
}

SimConfig read_sim_config(const json& j, const std::string& field) {
  json_in::expect_object(j, field,
                         {"width",
                          "height",
                          "obstacle_share",
                          "start",
                          "target",
                          "step_limit",
                          "speed_max",
                          "perception_radius",
                          "edge",
                          "edge_as_obstacles",
                          "placement",
                          "placement_min_distance",
                          "wished_speed",
                          "start_speed",
                          "start_heading",
                          "goal_tolerance",
                          "inertia_heading_tolerance",
                          "inertia_speed_tolerance",
                          "avoid_margin",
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
    throw InputError(f("edge_as_obstacles"),
                     "replaced by \"edge\": \"obstacle\" (true) or \"invisible\" (false); "
                     "\"wrap\" makes the grid a torus");
  if (j.contains("edge"))
    c.edge = read_choice<Edge>(
        j["edge"], f("edge"),
        {{"invisible", Edge::invisible}, {"obstacle", Edge::obstacle}, {"wrap", Edge::wrap}});
  if (j.contains("placement"))
    c.placement = read_choice<Placement>(j["placement"], f("placement"),
                                         {{"corners", Placement::corners},
                                          {"centre", Placement::centre},
                                          {"random", Placement::random}});
  if (j.contains("placement_min_distance"))
    c.placement_min_distance =
        json_in::number(j["placement_min_distance"], f("placement_min_distance"));
  number("wished_speed", c.wished_speed);
  if (j.contains("start_speed"))
    c.start_speed = json_in::number(j["start_speed"], f("start_speed"));
  if (j.contains("start_heading"))
    c.start_heading = json_in::number(j["start_heading"], f("start_heading"));
  number("goal_tolerance", c.goal_tolerance);
  number("inertia_heading_tolerance", c.inertia_heading_tolerance);
  number("inertia_speed_tolerance", c.inertia_speed_tolerance);
  number("avoid_margin", c.avoid_margin);
  if (j.contains("avoid_speed"))
    c.avoid_speed =
        read_choice<AvoidSpeed>(j["avoid_speed"], f("avoid_speed"),
                                {{"current", AvoidSpeed::current}, {"wished", AvoidSpeed::wished}});
  validate(c, field);
  return c;
}

nlohmann::ordered_json to_json(const SimConfig& c) {
  nlohmann::ordered_json j;
  auto cell = [](Cell x) { return nlohmann::ordered_json{{"x", x.x}, {"y", x.y}}; };
  j["width"] = c.width;
  j["height"] = c.height;
  j["obstacle_share"] = c.obstacle_share;
  const bool fixed = c.placement != Placement::random;
  j["placement"] = to_string(c.placement);
  // The fixed placements' cells are written as the corners' explicit start and target, which
  // read back as the same cells.
  if (fixed) {
    if (c.placement == Placement::corners) {
      j["start"] = cell(c.start_cell());
      j["target"] = cell(c.target_cell());
    }
  } else {
    j["placement_min_distance"] = c.placement_min_distance.value_or(kPlacementMinDistance);
  }
  j["step_limit"] = c.step_limit;
  j["speed_max"] = c.speed_max;
  j["perception_radius"] = c.perception_radius;
  j["edge"] = to_string(c.edge);
  j["wished_speed"] = c.wished_speed;
  j["start_speed"] = c.start_speed.value_or(c.wished_speed);
  // Absent with random placement and no start heading: each run heads toward its own target.
  if (c.start_heading || fixed)
    j["start_heading"] =
        c.start_heading.value_or(goal_bearing(c, centre(c.start_cell()), c.target_cell()));
  j["goal_tolerance"] = c.goal_tolerance;
  j["inertia_heading_tolerance"] = c.inertia_heading_tolerance;
  j["inertia_speed_tolerance"] = c.inertia_speed_tolerance;
  j["avoid_margin"] = c.avoid_margin;
  j["avoid_speed"] = c.avoid_speed == AvoidSpeed::current ? "current" : "wished";
  return j;
}

}  // namespace intervote::sim
