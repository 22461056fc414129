#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "intervote/pipeline/action_selector.hpp"
#include "intervote/random.hpp"
#include "intervote/sim/behaviors.hpp"
#include "intervote/sim/config.hpp"
#include "intervote/sim/method.hpp"
#include "intervote/sim/run_result.hpp"
#include "intervote/sim/smoothness.hpp"
#include "intervote/sim/world.hpp"

namespace intervote::sim {

// Why the agent did not move on a step (§4.3): the selector found no action, or the action
// would end on an obstacle or off the grid.
enum class Lock { none, no_action, blocked };
std::string_view to_string(Lock l);

// One step as a trace sees it.
struct StepRecord {
  std::size_t step = 0;         // 1, 2, ...
  Vec2 position;                // the agent's position after the step
  std::optional<Point> action;  // (speed, heading) chosen; none when the selector found none
  Lock lock = Lock::none;
  double decision_us = 0;        // wall time of ActionSelector::decide
  double decision_cpu_us = 0;    // its thread CPU time
  std::size_t agenda = 0;        // agenda size of the decision
  std::size_t perceived = 0;     // obstacles perceived (AvoidObstacle behaviours)
  double clearance = 0;          // World::clearance of the position after the step
  bool reached = false;          // the agent is on the target cell
  const World* world = nullptr;  // the world during the step (valid during the call)
  // The decision's inputs (valid until the next step): what a workload recorder replays.
  const std::vector<Behavior>* behaviors = nullptr;
  std::optional<Point> current;     // the agent's action before the step
  std::uint64_t decision_seed = 0;  // the seed the decision was given
};
using StepObserver = std::function<void(const StepRecord&)>;

// Where a move would take the agent: Lock::blocked when it ends off the grid or on an obstacle
// cell, else Lock::none and `to` set (its image on the grid when the world wraps).
Lock try_move(const World& world, Vec2 from, double speed, double heading, Vec2& to);

// The two seeds of a run. The world (placement, obstacles and every change) draws from `world`
// alone, the decisions from `decisions` alone: runs that share a world seed meet the same
// obstacles whatever their method, but for where the world must keep clear of the agent
// (World::change).
struct RunSeeds {
  std::uint64_t world = 0;
  std::uint64_t decisions = 0;
};

// One run of the experiment, a step at a time. Each step: the environment changes, the agent
// perceives, decides and moves. A locked step leaves the agent's position and current action
// as they were. Deterministic in (config, method, rate, seeds) but for the decision times.
class Episode {
 public:
  // A random world (and, with Placement::random, start and target) from the world seed. Throws
  // InputError on a bad config ("width", ...), rate ("rate") or a method this build cannot run
  // ("method").
  Episode(const SimConfig& config, const Method& method, double rate, RunSeeds seeds);
  // A given world (its target is the config's; needs a fixed placement), the agent at the centre
  // of the start cell; the world's changes draw from seeds.world.
  Episode(const SimConfig& config, const Method& method, double rate, RunSeeds seeds, World world);

  // One step; requires !done().
  StepRecord step();
  // Reached the target, or took step_limit steps.
  bool done() const;
  bool reached() const { return reached_; }
  std::size_t steps() const { return steps_; }

  const World& world() const { return world_; }
  const AgentState& agent() const { return agent_; }
  // Sets the agent's position and current action (tests; the position's cell must be free).
  void place_agent(const AgentState& a);

  // The run's result so far (complete once done()).
  RunResult result(std::size_t run = 0) const;

 private:
  Episode(const SimConfig& config, const Method& method, double rate, RunSeeds seeds,
          std::pair<World, Cell> world_and_start);

  SimConfig config_;
  Method method_;
  double rate_;
  RunSeeds seeds_;
  std::shared_ptr<const Domain> domain_;
  ActionSelector selector_;
  Workspace workspace_;  // the decisions' buffers, from step to step
  World world_;
  AgentState agent_;
  std::size_t moving_ = 0;
  std::size_t steps_ = 0;
  bool reached_ = false;
  std::size_t locked_no_action_ = 0;
  std::size_t locked_blocked_ = 0;
  std::vector<double> decision_us_;
  std::vector<double> decision_cpu_us_;
  std::vector<std::size_t> agenda_;
  std::vector<Behavior> behaviors_;  // the last step's, which its StepRecord points to
  Smoothness smoothness_;
  double clearance_min_ = std::numeric_limits<double>::infinity();  // none seen yet
};

// One run to the end (the runner's entry point). Fills every field of RunResult, `run` and
// the seeds as given; the observer, if any, sees every step.
RunResult run_episode(const SimConfig& config, const Method& method, double rate, std::size_t run,
                      RunSeeds seeds, const StepObserver* observer = nullptr);

}  // namespace intervote::sim
