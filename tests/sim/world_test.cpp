// The grid world (§4.3 of the paper): movement, the grid's edge, perception within the radius,
// and the environment's change moving exactly the stated number of obstacles.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "intervote/error.hpp"
#include "intervote/random.hpp"
#include "intervote/sim/config.hpp"
#include "intervote/sim/episode.hpp"
#include "intervote/sim/placement.hpp"
#include "intervote/sim/world.hpp"

namespace {

using intervote::InputError;
using intervote::Rng;
using intervote::sim::Cell;
using intervote::sim::Lock;
using intervote::sim::Vec2;
using intervote::sim::World;

std::set<std::pair<int, int>> as_set(const std::vector<Cell>& cells) {
  std::set<std::pair<int, int>> s;
  for (const Cell& c : cells)
    s.insert({c.x, c.y});
  return s;
}

TEST(sim_grid, DisplacementIsNetLogosHeading) {
  using intervote::sim::displacement;
  // 0 north (+y), 90 east (+x), clockwise.
  EXPECT_NEAR(displacement(1, 0).x, 0, 1e-15);
  EXPECT_NEAR(displacement(1, 0).y, 1, 1e-15);
  EXPECT_NEAR(displacement(1, 90).x, 1, 1e-15);
  EXPECT_NEAR(displacement(1, 90).y, 0, 1e-15);
  EXPECT_NEAR(displacement(2, 180).y, -2, 1e-15);
  EXPECT_NEAR(displacement(1, 270).x, -1, 1e-15);
  EXPECT_NEAR(displacement(std::sqrt(2.0), 45).x, 1, 1e-15);
  EXPECT_NEAR(displacement(std::sqrt(2.0), 45).y, 1, 1e-15);
  EXPECT_EQ(displacement(0, 123).x, 0);
}

TEST(sim_grid, BearingCellsAndDistances) {
  using namespace intervote::sim;
  EXPECT_NEAR(bearing({0.5, 0.5}, {20.5, 20.5}), 45, 1e-12);
  EXPECT_NEAR(bearing({0.5, 0.5}, {0.5, 0}), 180, 1e-12);
  EXPECT_NEAR(bearing({0.5, 0.5}, {0, 0.5}), 270, 1e-12);
  EXPECT_EQ(bearing({1, 1}, {1, 1}), 0);
  EXPECT_EQ(cell_of({0.999, 2.0}), (Cell{0, 2}));
  EXPECT_EQ(cell_of({-0.1, 0}), (Cell{-1, 0}));
  EXPECT_DOUBLE_EQ(near_distance({0.5, 0.5}, {2, 0}), 1.5);
  EXPECT_DOUBLE_EQ(far_distance({0.5, 0.5}, {2, 0}), std::hypot(2.5, 0.5));
  EXPECT_DOUBLE_EQ(near_distance({0.5, 0.5}, {1, 1}), std::hypot(0.5, 0.5));
  EXPECT_DOUBLE_EQ(far_distance({0.5, 0.5}, {1, 1}), std::hypot(1.5, 1.5));
}

TEST(sim_world, MoveOffTheGridIsBlocked) {
  const World w(5, 5, {4, 4}, {});
  Vec2 to{-7, -7};
  EXPECT_EQ(intervote::sim::try_move(w, {0.5, 0.5}, 1, 180, to), Lock::blocked);   // y = -0.5
  EXPECT_EQ(intervote::sim::try_move(w, {0.5, 0.5}, 1, 270, to), Lock::blocked);   // x = -0.5
  EXPECT_EQ(intervote::sim::try_move(w, {4.5, 2.5}, 0.6, 90, to), Lock::blocked);  // x = 5.1
  // The grid is [0, 5): a move ending exactly on its far edge is off it.
  EXPECT_EQ(intervote::sim::try_move(w, {4.5, 2.5}, 0.5, 90, to), Lock::blocked);
  EXPECT_EQ(to.x, -7);  // untouched on a blocked move
  ASSERT_EQ(intervote::sim::try_move(w, {4.5, 2.5}, 0.4, 90, to), Lock::none);
  EXPECT_DOUBLE_EQ(to.x, 4.9);
  EXPECT_NEAR(to.y, 2.5, 1e-15);
}

TEST(sim_world, MoveOntoAnObstacleIsBlockedOnlyWhereItEnds) {
  const World w(5, 5, {4, 4}, {{1, 0}});
  Vec2 to;
  EXPECT_EQ(intervote::sim::try_move(w, {0.5, 0.5}, 1, 90, to), Lock::blocked);  // ends in (1, 0)
  ASSERT_EQ(intervote::sim::try_move(w, {0.5, 0.5}, 0.4, 90, to), Lock::none);
  EXPECT_NEAR(to.x, 0.9, 1e-15);
  // Passing over the obstacle is allowed: only the cell the move ends in counts.
  ASSERT_EQ(intervote::sim::try_move(w, {0.5, 0.5}, 2, 90, to), Lock::none);
  EXPECT_NEAR(to.x, 2.5, 1e-15);
}

TEST(sim_world, PerceivesObstacleCentresWithinTheRadius) {
  // Distances from (3.5, 3.5) to the centres: (4,3) 1, (1,3) 2, (3,5) 2, (5,4) sqrt 5,
  // (5,5) sqrt 8, (0,3) 3.
  const World w(7, 7, {6, 6}, {{3, 5}, {5, 5}, {4, 3}, {1, 3}, {0, 3}, {5, 4}});
  const std::vector<Cell> seen = w.perceive({3.5, 3.5}, 2, false);
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[0], (Cell{1, 3}));  // row by row from the bottom left
  EXPECT_EQ(seen[1], (Cell{4, 3}));
  EXPECT_EQ(seen[2], (Cell{3, 5}));
  EXPECT_EQ(w.perceive({3.5, 3.5}, 1, false).size(), 1u);
  EXPECT_TRUE(w.perceive({3.5, 3.5}, 0.99, false).empty());
  EXPECT_EQ(w.perceive({3.5, 3.5}, 2.25, false).size(), 4u);  // adds (5, 4)
}

TEST(sim_world, PerceivesTheEdgeOnlyWhenAsked) {
  const World w(5, 5, {4, 4}, {});
  EXPECT_TRUE(w.perceive({0.5, 0.5}, 1, false).empty());
  const std::vector<Cell> edge = w.perceive({0.5, 0.5}, 1, true);
  ASSERT_EQ(edge.size(), 2u);  // (-1, -1) is sqrt 2 away
  EXPECT_EQ(edge[0], (Cell{0, -1}));
  EXPECT_EQ(edge[1], (Cell{-1, 0}));
}

TEST(sim_world, RejectsBadWorlds) {
  EXPECT_THROW(World(5, 5, {4, 4}, {{4, 4}}), InputError);  // on the target
  EXPECT_THROW(World(5, 5, {4, 4}, {{5, 0}}), InputError);  // off the grid
  EXPECT_THROW(World(5, 5, {4, 4}, {{1, 1}, {1, 1}}), InputError);
  EXPECT_THROW(World(5, 5, {5, 4}, {}), InputError);
}

TEST(sim_world, MovingObstaclesRoundsTheRateOfTheObstacles) {
  using intervote::sim::moving_obstacles;
  // 110 obstacles (25% of 21 × 21 = 110.25): 5.5, 11, 16.5, 22, 27.5 round half up.
  EXPECT_EQ(moving_obstacles(5, 110), 6u);
  EXPECT_EQ(moving_obstacles(10, 110), 11u);
  EXPECT_EQ(moving_obstacles(15, 110), 17u);
  EXPECT_EQ(moving_obstacles(20, 110), 22u);
  EXPECT_EQ(moving_obstacles(25, 110), 28u);
  EXPECT_EQ(moving_obstacles(0, 110), 0u);
  EXPECT_EQ(moving_obstacles(100, 110), 110u);
  EXPECT_THROW(moving_obstacles(101, 110), InputError);
  EXPECT_THROW(moving_obstacles(-1, 110), InputError);
  EXPECT_THROW(moving_obstacles(std::nan(""), 110), InputError);
}

TEST(sim_world, RandomWorldKeepsStartAndTargetFree) {
  const intervote::sim::SimConfig config;
  EXPECT_EQ(config.obstacle_count(), 110u);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Rng rng(seed);
    const World w = World::random(config, {config.start_cell(), config.target_cell()}, rng);
    EXPECT_EQ(w.obstacles().size(), 110u);
    EXPECT_EQ(as_set(w.obstacles()).size(), 110u);
    EXPECT_FALSE(w.obstacle({0, 0}));
    EXPECT_FALSE(w.obstacle({20, 20}));
  }
}

TEST(sim_world, ChangeMovesExactlyTheStatedNumberNeverOntoAgentOrTarget) {
  const intervote::sim::SimConfig config;
  Rng rng(7);
  World w = World::random(config, {config.start_cell(), config.target_cell()}, rng);
  for (double rate : {5.0, 10.0, 15.0, 20.0, 25.0}) {
    const std::size_t k = intervote::sim::moving_obstacles(rate, w.obstacles().size());
    for (int step = 0; step < 200; ++step) {
      // The agent on a free cell, often one with obstacles around it.
      Cell agent{static_cast<int>(rng.index(21)), static_cast<int>(rng.index(21))};
      while (w.obstacle(agent) || agent == w.target())
        agent = {static_cast<int>(rng.index(21)), static_cast<int>(rng.index(21))};
      const auto before = as_set(w.obstacles());
      w.change(k, agent, rng.next());
      const auto after = as_set(w.obstacles());
      ASSERT_EQ(after.size(), 110u);
      ASSERT_EQ(w.obstacles().size(), 110u);
      std::vector<std::pair<int, int>> left, arrived;
      std::set_difference(before.begin(), before.end(), after.begin(), after.end(),
                          std::back_inserter(left));
      std::set_difference(after.begin(), after.end(), before.begin(), before.end(),
                          std::back_inserter(arrived));
      ASSERT_EQ(left.size(), k) << "rate " << rate;
      ASSERT_EQ(arrived.size(), k) << "rate " << rate;
      ASSERT_FALSE(w.obstacle(agent));
      ASSERT_FALSE(w.obstacle(w.target()));
      for (const Cell& c : w.obstacles())
        ASSERT_TRUE(w.obstacle(c));
    }
  }
}

TEST(sim_world, ChangeHasOnlyTheCellsLeftToGoTo) {
  // 4 × 1: the agent at 0, an obstacle at 1, the target at 3: the only free cell is 2.
  World w(4, 1, {3, 0}, {{1, 0}});
  Rng rng(1);
  w.change(1, {0, 0}, 1);
  ASSERT_EQ(w.obstacles().size(), 1u);
  EXPECT_EQ(w.obstacles()[0], (Cell{2, 0}));
  // 3 × 1: no cell to go to at all.
  World full(3, 1, {2, 0}, {{1, 0}});
  EXPECT_THROW(full.change(1, {0, 0}, 1), InputError);
  EXPECT_THROW(w.change(2, {0, 0}, 1), InputError);  // more than the obstacles
}

}  // namespace
