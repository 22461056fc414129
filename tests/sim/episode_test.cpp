// Episodes: lock detection for each cause, reaching the target, the path's smoothness and
// clearance, determinism, and a default episode for every built-in method.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "intervote/error.hpp"
#include "intervote/sim/episode.hpp"
#include "intervote/sim/smoothness.hpp"

namespace {

using intervote::InputError;
using intervote::sim::AgentState;
using intervote::sim::Cell;
using intervote::sim::Episode;
using intervote::sim::Lock;
using intervote::sim::Method;
using intervote::sim::method_by_name;
using intervote::sim::RunResult;
using intervote::sim::SimConfig;
using intervote::sim::World;

SimConfig small(int width, int height, Cell target) {
  SimConfig c;
  c.width = width;
  c.height = height;
  c.obstacle_share = 0;
  c.target = target;
  return c;
}

// The agent at the centre of (2, 2) of a 5 × 5 grid, every neighbour an obstacle.
World surrounded() {
  std::vector<Cell> ring;
  for (int y = 1; y <= 3; ++y)
    for (int x = 1; x <= 3; ++x)
      if (x != 2 || y != 2) ring.push_back({x, y});
  return World(5, 5, {4, 4}, ring);
}

TEST(sim_episode, NoActionWhenEveryDiscreteAlternativeHitsAnObstacle) {
  // Speed 1: every heading at speed 1 ends in (or passes over) a neighbour; the four orthogonal
  // sectors cover the circle from a near distance of 0.5, so each discrete alternative (all at
  // speed 1) is removed.
  Episode e(small(5, 5, {4, 4}), method_by_name("no-indiff-1"), 0, {1, 1}, surrounded());
  e.place_agent({{2.5, 2.5}, 1, 0});
  const auto rec = e.step();
  EXPECT_EQ(rec.lock, Lock::no_action);
  EXPECT_FALSE(rec.action.has_value());
  EXPECT_EQ(rec.agenda, 0u);
  EXPECT_EQ(rec.perceived, 8u);
  EXPECT_DOUBLE_EQ(rec.position.x, 2.5);
  EXPECT_DOUBLE_EQ(rec.position.y, 2.5);
  const RunResult r = e.result();
  EXPECT_EQ(r.locked_no_action, 1u);
  EXPECT_EQ(r.locked_blocked, 0u);
  EXPECT_EQ(r.steps, 1u);
}

TEST(sim_episode, IntervalsKeepTheSlowMovesAndDoNotLock) {
  // The same situation with intervals: AvoidObstacle's [0, 1] keeps the speeds below 0.5.
  for (const char* name : {"median-before", "median-after", "one-of-result"}) {
    SCOPED_TRACE(name);
    Episode e(small(5, 5, {4, 4}), method_by_name(name), 0, {1, 1}, surrounded());
    e.place_agent({{2.5, 2.5}, 1, 0});
    const auto rec = e.step();
    ASSERT_EQ(rec.lock, Lock::none);
    ASSERT_TRUE(rec.action.has_value());
    EXPECT_LT((*rec.action)[0], 0.5 + 1e-12);
    EXPECT_EQ(intervote::sim::cell_of(rec.position), (Cell{2, 2}));
  }
}

TEST(sim_episode, OffTheGridIsBlocked) {
  // No obstacles; heading 180 at speed 1 from (0.5, 0.5). GoFast (heading replaced by the current
  // one) and Inertia both propose (1, 180), TowardGoal (1, 45): Inverse Borda gives 5.5, 7, 5.5,
  // so (1, 180) wins and would end at y = -0.5.
  Episode e(small(5, 5, {4, 4}), method_by_name("no-indiff-1"), 0, {1, 1});
  e.place_agent({{0.5, 0.5}, 1, 180});
  const auto rec = e.step();
  ASSERT_TRUE(rec.action.has_value());
  EXPECT_NEAR((*rec.action)[1], 180, 1e-12);
  EXPECT_EQ(rec.lock, Lock::blocked);
  EXPECT_DOUBLE_EQ(rec.position.y, 0.5);
  EXPECT_EQ(e.agent().heading, 180);  // a locked step keeps the current action
  EXPECT_EQ(e.result().locked_blocked, 1u);
  EXPECT_EQ(e.result().locked_no_action, 0u);

  // With the edge perceived as obstacles, the move is forbidden and the agent moves.
  SimConfig edge = small(5, 5, {4, 4});
  edge.edge = intervote::sim::Edge::obstacle;
  Episode f(edge, method_by_name("no-indiff-1"), 0, {1, 1});
  f.place_agent({{0.5, 0.5}, 1, 180});
  const auto moved = f.step();
  EXPECT_EQ(moved.lock, Lock::none);
  // Off-grid centres within 2 of (0.5, 0.5): (0, -1), (-1, 0) at 1, (-1, -1), (1, -1), (-1, 1)
  // at sqrt 2, (0, -2), (-2, 0) at 2.
  EXPECT_EQ(moved.perceived, 7u);
}

TEST(sim_episode, UnperceivedObstacleBlocks) {
  // Perception radius 0: no AvoidObstacle, so the straight move east ends on the obstacle.
  SimConfig c = small(5, 2, {4, 0});
  c.perception_radius = 0;
  c.start_heading = 90;
  Episode e(c, method_by_name("median-after"), 0, {1, 1}, World(5, 2, {4, 0}, {{1, 0}}));
  const auto rec = e.step();
  EXPECT_EQ(rec.perceived, 0u);
  EXPECT_EQ(rec.lock, Lock::blocked);
  EXPECT_DOUBLE_EQ(rec.position.x, 0.5);
  EXPECT_EQ(e.result().locked_blocked, 1u);
}

TEST(sim_episode, StraightCorridorReachesTheTargetInFourSteps) {
  // 5 × 1, no obstacles, start (0, 0) heading east at the wished speed 1: four moves of one cell.
  // With intervals the winner is TowardGoal's (1, [80, 100]) or Inertia's (1, [85, 95]) (Inverse
  // Borda 5 each against GoFast's 8), both of median heading 90.
  SimConfig c = small(5, 1, {4, 0});
  for (const char* name :
       {"no-indiff-1", "no-indiff-2", "product", "median-before", "median-after"}) {
    SCOPED_TRACE(name);
    const RunResult r = intervote::sim::run_episode(c, method_by_name(name), 0, 3, {99, 99});
    EXPECT_TRUE(r.success);
    EXPECT_EQ(r.steps, 4u);
    EXPECT_EQ(r.locked(), 0u);
    EXPECT_EQ(r.method, name);
    EXPECT_EQ(r.run, 3u);
    EXPECT_EQ(r.seed, 99u);
  }
}

TEST(sim_smoothness, MeanHeadingChangeBetweenMovesOnTheCircle) {
  intervote::sim::Smoothness s(intervote::sim::action_domain(SimConfig{})[1]);
  EXPECT_FALSE(s.value().has_value());  // no move
  s.add_move(350);
  EXPECT_FALSE(s.value().has_value());  // one move: no change yet
  s.add_move(10);                       // through the seam: 20, not 340
  EXPECT_DOUBLE_EQ(*s.value(), 20);
  s.add_move(10);  // 0
  EXPECT_DOUBLE_EQ(*s.value(), 10);
  s.add_move(340);  // 30 the short way round
  EXPECT_DOUBLE_EQ(*s.value(), 50.0 / 3);
  s.add_move(160);  // 180, the most a change can be
  EXPECT_DOUBLE_EQ(*s.value(), 230.0 / 4);
}

TEST(sim_episode, ClearanceAndSmoothnessOfAStraightRun) {
  // 5 × 2, perception radius 0 (no AvoidObstacle), one obstacle at (2, 1) above the corridor
  // y = 0: median-after moves east at speed 1 along y = 0.5 (as in the corridor above), to
  // (1.5, 0.5), (2.5, 0.5), (3.5, 0.5), (4.5, 0.5). The obstacle's square [2, 3] × [1, 2] is
  // sqrt(0.5²+0.5²), 0.5, sqrt(0.5²+0.5²), sqrt(1.5²+0.5²) away: the least is 0.5 (under the
  // obstacle). Three heading changes of 0 (up to the rounding of the moves' sin and cos).
  SimConfig c = small(5, 2, {4, 0});
  c.perception_radius = 0;
  c.start_heading = 90;
  const World world(5, 2, {4, 0}, {{2, 1}});
  Episode e(c, method_by_name("median-after"), 0, {1, 1}, world);
  std::vector<double> clearance;
  while (!e.done())
    clearance.push_back(e.step().clearance);
  ASSERT_EQ(clearance.size(), 4u);
  const double expected[] = {std::sqrt(0.5), 0.5, std::sqrt(0.5), std::sqrt(2.5)};
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(clearance[k], expected[k], 1e-12) << k;
  const RunResult r = e.result();
  EXPECT_TRUE(r.success);
  ASSERT_TRUE(r.clearance_min.has_value());
  EXPECT_NEAR(*r.clearance_min, 0.5, 1e-12);
  ASSERT_TRUE(r.smoothness.has_value());
  EXPECT_NEAR(*r.smoothness, 0, 1e-9);

  // Without obstacles there is no clearance to measure; a run of one move has no change.
  SimConfig one = small(5, 1, {4, 0});
  one.start = Cell{3, 0};
  const RunResult short_run =
      intervote::sim::run_episode(one, method_by_name("median-after"), 0, 0, {1, 1});
  EXPECT_EQ(short_run.steps, 1u);
  EXPECT_FALSE(short_run.smoothness.has_value());
  EXPECT_FALSE(short_run.clearance_min.has_value());
}

TEST(sim_episode, ALockedStepIsNoMoveButCountsForClearance) {
  // The surrounded agent of no-indiff-1 never moves: no smoothness. From the centre of (2, 2)
  // the nearest squares, the four orthogonal neighbours', are 0.5 away (the diagonal ones
  // sqrt(0.5)); every step counts, locked or not.
  SimConfig c = small(5, 5, {4, 4});
  c.step_limit = 3;
  Episode e(c, method_by_name("no-indiff-1"), 0, {1, 1}, surrounded());
  e.place_agent({{2.5, 2.5}, 1, 0});
  while (!e.done())
    EXPECT_EQ(e.step().lock, Lock::no_action);
  const RunResult r = e.result();
  EXPECT_FALSE(r.smoothness.has_value());
  EXPECT_EQ(r.clearance_min, std::optional<double>(0.5));
}

TEST(sim_episode, ObserverSeesEveryStep) {
  const SimConfig c;
  std::vector<intervote::sim::StepRecord> trace;
  // The least distance to an obstacle's square, by plain geometry in the step's world (valid
  // during the call only).
  double least = std::numeric_limits<double>::infinity();
  const intervote::sim::StepObserver observe = [&](const intervote::sim::StepRecord& r) {
    trace.push_back(r);
    EXPECT_EQ(r.world->obstacles().size(), 110u);
    EXPECT_FALSE(r.world->obstacle(intervote::sim::cell_of(r.position)));
    double here = std::numeric_limits<double>::infinity();
    for (const Cell& o : r.world->obstacles()) {
      const double dx = std::max({o.x - r.position.x, 0.0, r.position.x - (o.x + 1)});
      const double dy = std::max({o.y - r.position.y, 0.0, r.position.y - (o.y + 1)});
      here = std::min(here, std::sqrt(dx * dx + dy * dy));
    }
    EXPECT_NEAR(r.clearance, here, 1e-12);
    least = std::min(least, here);
  };
  const RunResult r =
      intervote::sim::run_episode(c, method_by_name("no-indiff-2"), 25, 0, {5, 5}, &observe);
  ASSERT_EQ(trace.size(), r.steps);
  std::size_t no_action = 0, blocked = 0, agenda_max = 0;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    EXPECT_EQ(trace[i].step, i + 1);
    no_action += trace[i].lock == Lock::no_action;
    blocked += trace[i].lock == Lock::blocked;
    EXPECT_EQ(trace[i].lock == Lock::no_action, !trace[i].action.has_value());
    agenda_max = std::max(agenda_max, trace[i].agenda);
  }
  EXPECT_EQ(no_action, r.locked_no_action);
  EXPECT_EQ(blocked, r.locked_blocked);
  EXPECT_EQ(agenda_max, r.agenda_max);
  EXPECT_EQ(trace.back().reached, r.success);

  // Smoothness from the trace.
  std::vector<double> headings;  // of the moves: not locked, speed above 0
  for (const auto& step : trace)
    if (step.lock == Lock::none && (*step.action)[0] > 0) headings.push_back((*step.action)[1]);
  ASSERT_GE(headings.size(), 2u);
  double change = 0;
  for (std::size_t k = 1; k < headings.size(); ++k) {
    const double d = std::fmod(std::fabs(headings[k] - headings[k - 1]), 360.0);
    change += std::min(d, 360 - d);
  }
  ASSERT_TRUE(r.smoothness.has_value());
  EXPECT_NEAR(*r.smoothness, change / static_cast<double>(headings.size() - 1), 1e-9);
  EXPECT_GT(*r.smoothness, 0);
  ASSERT_TRUE(r.clearance_min.has_value());
  EXPECT_NEAR(*r.clearance_min, least, 1e-12);
}

void expect_same_run(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.rate, b.rate);
  EXPECT_EQ(a.run, b.run);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.locked_no_action, b.locked_no_action);
  EXPECT_EQ(a.locked_blocked, b.locked_blocked);
  EXPECT_EQ(a.agenda_mean, b.agenda_mean);
  EXPECT_EQ(a.agenda_max, b.agenda_max);
  EXPECT_EQ(a.smoothness, b.smoothness);
  EXPECT_EQ(a.clearance_min, b.clearance_min);
}

TEST(sim_episode, SameSeedSameRun) {
  const SimConfig c;
  for (const std::string& name : intervote::sim::paper_method_names()) {
    SCOPED_TRACE(name);
    const Method m = method_by_name(name);
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      std::vector<intervote::sim::Vec2> path_a, path_b;
      const intervote::sim::StepObserver a = [&](const auto& r) { path_a.push_back(r.position); };
      const intervote::sim::StepObserver b = [&](const auto& r) { path_b.push_back(r.position); };
      expect_same_run(intervote::sim::run_episode(c, m, 15, 7, {seed, seed}, &a),
                      intervote::sim::run_episode(c, m, 15, 7, {seed, seed}, &b));
      ASSERT_EQ(path_a.size(), path_b.size());
      for (std::size_t i = 0; i < path_a.size(); ++i) {
        ASSERT_EQ(path_a[i].x, path_b[i].x);
        ASSERT_EQ(path_a[i].y, path_b[i].y);
      }
    }
  }
  // The seed does matter: different seeds, different worlds.
  EXPECT_NE(Episode(c, method_by_name("product"), 5, {1, 1}).world().obstacles(),
            Episode(c, method_by_name("product"), 5, {2, 2}).world().obstacles());
}

TEST(sim_episode, DefaultEpisodeOfEveryMethodRunsToTheEnd) {
  const SimConfig c;
  for (const std::string& name : intervote::sim::builtin_method_names()) {
    SCOPED_TRACE(name);
    if (!intervote::sim::available(method_by_name(name))) continue;  // a build without NLopt
    const RunResult r = intervote::sim::run_episode(c, method_by_name(name), 15, 4, {2024, 2024});
    EXPECT_EQ(r.method, name);
    EXPECT_EQ(r.rate, 15);
    EXPECT_EQ(r.run, 4u);
    EXPECT_EQ(r.seed, 2024u);
    EXPECT_GE(r.steps, 1u);
    EXPECT_LE(r.steps, c.step_limit);
    if (!r.success) {
      EXPECT_EQ(r.steps, c.step_limit);
    }
    // At most 1 patch a step, from (0.5, 0.5) to the nearest point of the target cell (20, 20)
    // takes at least 28 moves.
    if (r.success) {
      EXPECT_GE(r.steps - r.locked(), 28u);
    }
    EXPECT_LE(r.locked(), r.steps);
    EXPECT_GT(r.decision_us_mean, 0);
    EXPECT_LE(r.decision_us_median, r.decision_us_max);
    EXPECT_LE(r.decision_us_mean, r.decision_us_max);
    EXPECT_GE(static_cast<double>(r.agenda_max), r.agenda_mean);
  }
}

TEST(sim_episode, RejectsBadInput) {
  const SimConfig c;
  const Method m = method_by_name("product");
  try {
    const Episode episode(c, m, 101, {1, 1});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "rate");
  }
  SimConfig bad;
  bad.width = 0;
  EXPECT_THROW(Episode(bad, m, 5, {1, 1}), InputError);
  // A rate that moves more obstacles than there are free cells.
  SimConfig crowded;
  crowded.obstacle_share = 0.6;
  try {
    const Episode episode(crowded, m, 100, {1, 1});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "rate");
  }
  Episode e(small(5, 5, {4, 4}), m, 0, {1, 1}, surrounded());
  EXPECT_THROW(e.place_agent({{1.5, 1.5}, 1, 0}), InputError);  // onto an obstacle
  EXPECT_THROW(e.place_agent({{2.5, 2.5}, 4, 0}), InputError);  // above speed_max
  EXPECT_THROW(Episode(small(6, 5, {4, 4}), m, 0, {1, 1}, surrounded()), InputError);  // size
}

}  // namespace
