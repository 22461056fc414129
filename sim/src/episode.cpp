#include "intervote/sim/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "intervote/error.hpp"
#include "intervote/sim/placement.hpp"
#include "intervote/thread_clock.hpp"

namespace intervote::sim {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Independent generators of one run: the placement, the initial world, each step's change (from
// the world seed) and each step's decision (from the decisions' seed) draw from their own
// streams, so a different decision leaves the environment's draws unchanged.
enum Stream : std::uint64_t { kWorld = 1, kChange = 2, kDecision = 3, kPlacement = 4 };
std::uint64_t stream_seed(std::uint64_t seed, Stream stream, std::uint64_t index = 0) {
  return splitmix64(splitmix64(seed ^ splitmix64(stream)) + index);
}

const SimConfig& checked(const SimConfig& c) {
  validate(c);
  return c;
}

std::pair<World, Cell> initial_world(const SimConfig& c, std::uint64_t world_seed) {
  validate(c);
  Rng placement(stream_seed(world_seed, kPlacement));
  const Endpoints ends = place(c, placement);
  Rng rng(stream_seed(world_seed, kWorld));
  return {World::random(c, ends, rng), ends.start};
}

std::pair<World, Cell> given_world(const SimConfig& c, World world) {
  validate(c);
  if (c.placement == Placement::random)
    throw InputError("placement", "random places each run's start: give no world");
  if (world.wraps() != (c.edge == Edge::wrap))
    throw InputError("world", "wraps where the configuration's edge does not, or the reverse");
  if (world.target() != c.target_cell())
    throw InputError("world", "target differs from the configuration's");
  return {std::move(world), c.start_cell()};
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  if (v.size() % 2 == 1) return v[m];
  const double upper = v[m];
  return (*std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m)) + upper) / 2;
}

void summarise(const std::vector<double>& us, double& mean, double& med, double& max) {
  double sum = 0;
  for (double t : us)
    sum += t;
  mean = sum / static_cast<double>(us.size());
  med = median(us);
  max = *std::max_element(us.begin(), us.end());
}

}  // namespace

std::string_view to_string(Lock l) {
  switch (l) {
    case Lock::none:
      return "none";
    case Lock::no_action:
      return "no-action";
    case Lock::blocked:
      return "blocked";
  }
  return "?";
}

Lock try_move(const World& world, Vec2 from, double speed, double heading, Vec2& to) {
  const Vec2 end = world.image(moved(from, speed, heading));
  if (!world.on_grid(end) || world.obstacle(cell_of(end))) return Lock::blocked;
  to = end;
  return Lock::none;
}

Episode::Episode(const SimConfig& config, const Method& method, double rate, RunSeeds seeds)
    : Episode(config, method, rate, seeds, initial_world(config, seeds.world)) {}

Episode::Episode(const SimConfig& config, const Method& method, double rate, RunSeeds seeds,
                 World world)
    : Episode(config, method, rate, seeds, given_world(config, std::move(world))) {}

Episode::Episode(const SimConfig& config, const Method& method, double rate, RunSeeds seeds,
                 std::pair<World, Cell> world_and_start)
    : config_(checked(config)),
      method_(method),
      rate_(rate),
      seeds_(seeds),
      domain_(std::make_shared<const Domain>(action_domain(config_))),
      selector_(domain_, method_.options),
      world_(std::move(world_and_start.first)),
      smoothness_((*domain_)[1]) {
  require_available(method_);
  if (world_.width() != config_.width || world_.height() != config_.height)
    throw InputError("world", "size differs from the configuration's");
  const Cell start = world_and_start.second;
  if (world_.obstacle(start)) throw InputError("world", "an obstacle on the start cell");
  moving_ = moving_obstacles(rate, world_.obstacles().size());
  // While the agent is away from the target, the cells an obstacle may move to number
  // cells - obstacles - 2 (the agent's and the target).
  const std::size_t cells =
      static_cast<std::size_t>(config_.width) * static_cast<std::size_t>(config_.height);
  const std::size_t n = world_.obstacles().size();
  if (moving_ > (cells >= n + 2 ? cells - n - 2 : 0))
    throw InputError("rate", "moves " + std::to_string(moving_) +
                                 " obstacles a step, more than there are free cells");
  agent_.position = centre(start);
  agent_.speed = config_.start_speed.value_or(config_.wished_speed);
  agent_.heading =
      config_.start_heading.value_or(goal_bearing(config_, agent_.position, world_.target()));
  decision_us_.reserve(config_.step_limit);
  decision_cpu_us_.reserve(config_.step_limit);
  agenda_.reserve(config_.step_limit);
}

void Episode::place_agent(const AgentState& a) {
  if (!world_.on_grid(a.position) || world_.obstacle(cell_of(a.position)))
    throw InputError("agent.position", "must be a free cell of the grid");
  if (!(a.speed >= 0 && a.speed <= config_.speed_max))
    throw InputError("agent.speed", "must be in [0, speed_max]");
  if (!std::isfinite(a.heading)) throw InputError("agent.heading", "must be finite");
  agent_ = a;
  agent_.heading = wrap((*domain_)[1], a.heading);
  reached_ = cell_of(agent_.position) == world_.target();
}

bool Episode::done() const {
  return reached_ || steps_ >= config_.step_limit;
}

StepRecord Episode::step() {
  StepRecord rec;
  rec.step = ++steps_;
  // 1. The environment changes, then stays still while the agent perceives, decides and moves.
  world_.change(moving_, cell_of(agent_.position), stream_seed(seeds_.world, kChange, steps_));
  const std::vector<Cell> perceived =
      world_.perceive(agent_.position, config_.perception_radius, config_.edge == Edge::obstacle);
  // TowardGoal heads for the target's nearest image when the edge wraps.
  const Vec2 to_goal = offset(config_, agent_.position, centre(world_.target()));
  const Cell goal = cell_of({agent_.position.x + to_goal.x, agent_.position.y + to_goal.y});
  behaviors_ = make_behaviors(config_, method_, domain_, agent_, goal, perceived);
  const std::optional<Point> current = Point{agent_.speed, agent_.heading};
  rec.behaviors = &behaviors_;
  rec.current = current;
  rec.decision_seed = stream_seed(seeds_.decisions, kDecision, steps_);

  const std::int64_t c0 = thread_cpu_ns();
  const auto t0 = std::chrono::steady_clock::now();
  const Decision d = selector_.decide(behaviors_, current, rec.decision_seed, workspace_);
  const auto t1 = std::chrono::steady_clock::now();
  const std::int64_t c1 = thread_cpu_ns();
  rec.decision_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
  rec.decision_cpu_us = static_cast<double>(c1 - c0) / 1000;
  rec.agenda = d.agenda.size();
  rec.perceived = perceived.size();
  rec.action = d.action;
  decision_us_.push_back(rec.decision_us);
  decision_cpu_us_.push_back(rec.decision_cpu_us);
  agenda_.push_back(rec.agenda);

  // 2. The move, unless the step is locked.
  if (!d.action) {
    rec.lock = Lock::no_action;
    ++locked_no_action_;
  } else {
    const double speed = (*d.action)[0], heading = (*d.action)[1];
    Vec2 to;
    rec.lock = try_move(world_, agent_.position, speed, heading, to);
    if (rec.lock == Lock::blocked) {
      ++locked_blocked_;
    } else {
      agent_.position = to;
      agent_.speed = speed;
      agent_.heading = wrap((*domain_)[1], heading);
      if (speed > 0) smoothness_.add_move(agent_.heading);
    }
  }
  rec.clearance = world_.clearance(agent_.position);
  clearance_min_ = std::min(clearance_min_, rec.clearance);
  reached_ = cell_of(agent_.position) == world_.target();
  rec.position = agent_.position;
  rec.reached = reached_;
  rec.world = &world_;
  return rec;
}

RunResult Episode::result(std::size_t run) const {
  RunResult r;
  r.method = method_.name;
  r.rate = rate_;
  r.run = run;
  r.seed = seeds_.decisions;
  r.world_seed = seeds_.world;
  r.success = reached_;
  r.steps = steps_;
  r.locked_no_action = locked_no_action_;
  r.locked_blocked = locked_blocked_;
  if (!decision_us_.empty()) {
    summarise(decision_us_, r.decision_us_mean, r.decision_us_median, r.decision_us_max);
    summarise(decision_cpu_us_, r.decision_cpu_us_mean, r.decision_cpu_us_median,
              r.decision_cpu_us_max);
    std::size_t total = 0;
    for (std::size_t a : agenda_)
      total += a;
    r.agenda_mean = static_cast<double>(total) / static_cast<double>(agenda_.size());
    r.agenda_max = *std::max_element(agenda_.begin(), agenda_.end());
  }
  r.smoothness = smoothness_.value();
  if (std::isfinite(clearance_min_)) r.clearance_min = clearance_min_;
  return r;
}

RunResult run_episode(const SimConfig& config, const Method& method, double rate, std::size_t run,
                      RunSeeds seeds, const StepObserver* observer) {
  Episode e(config, method, rate, seeds);
  while (!e.done()) {
    const StepRecord rec = e.step();
    if (observer && *observer) (*observer)(rec);
  }
  return e.result(run);
}

}  // namespace intervote::sim
