// The world variants (edge: invisible / obstacle / wrap; placement: corners / centre / random)
// and the common random numbers: every method at a (rate, run) meets the same world.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>
#include <utility>
#include <vector>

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
using intervote::sim::Edge;
using intervote::sim::Episode;
using intervote::sim::Lock;
using intervote::sim::method_by_name;
using intervote::sim::Placement;
using intervote::sim::SimConfig;
using intervote::sim::StepObserver;
using intervote::sim::StepRecord;
using intervote::sim::Vec2;
using intervote::sim::World;

std::set<std::pair<int, int>> as_set(const std::vector<Cell>& cells) {
  std::set<std::pair<int, int>> s;
  for (const Cell& c : cells)
    s.insert({c.x, c.y});
  return s;
}

Cell random_free_cell(const World& w, Rng& rng) {
  for (;;) {
    const Cell c{static_cast<int>(rng.index(21)), static_cast<int>(rng.index(21))};
    if (!w.obstacle(c) && c != w.target()) return c;
  }
}

// The change's draws are the documented ones (world.hpp), transcribed here on their own: the
// movers are a partial Fisher-Yates pick from Rng(seed); mover i draws cells uniformly from
// Rng(seed + 0x9e3779b97f4a7c15 (i + 1)) until one is free before the change, untaken by an
// earlier mover, neither the agent's nor the target.
TEST(sim_variants, ChangeDrawsAsDocumented) {
  const SimConfig config;
  Rng rng(3);
  World w = World::random(config, {config.start_cell(), config.target_cell()}, rng);
  for (std::uint64_t seed : {1ULL, 77ULL, 0xfeedULL}) {
    const Cell agent = random_free_cell(w, rng);
    std::vector<Cell> expected = w.obstacles();
    std::set<std::pair<int, int>> occupied = as_set(expected);
    Rng pick(seed);
    std::vector<std::size_t> which(expected.size());
    for (std::size_t i = 0; i < which.size(); ++i)
      which[i] = i;
    const std::size_t k = 28;  // 25 % of 110
    for (std::size_t i = 0; i < k; ++i)
      std::swap(which[i], which[i + pick.index(which.size() - i)]);
    std::vector<Cell> to;
    for (std::size_t i = 0; i < k; ++i) {
      Rng own(seed + 0x9e3779b97f4a7c15ULL * (which[i] + 1));
      for (;;) {
        const std::size_t c = own.index(441);
        const Cell cell{static_cast<int>(c % 21), static_cast<int>(c / 21)};
        if (occupied.count({cell.x, cell.y}) || cell == agent || cell == w.target()) continue;
        occupied.insert({cell.x, cell.y});
        to.push_back(cell);
        break;
      }
    }
    for (std::size_t i = 0; i < k; ++i)
      expected[which[i]] = to[i];
    w.change(k, agent, seed);
    EXPECT_EQ(w.obstacles(), expected) << "seed " << seed;
  }
}

// Two copies of a world changed from the same seed with the agent on different cells differ
// only if one copy's obstacle landed on the other's agent cell: the first mover whose draws
// differ accepted, in one copy, the cell the other copy refused for its agent. And most changes
// do not differ at all.
TEST(sim_variants, WorldsWithDifferentAgentsDifferOnlyThroughTheAgentsCells) {
  const SimConfig config;
  Rng rng(11);
  std::size_t same = 0, trials = 0;
  for (int world = 0; world < 10; ++world) {
    World a = World::random(config, {config.start_cell(), config.target_cell()}, rng);
    World b = a;
    for (int step = 0; step < 60; ++step, ++trials) {
      const Cell agent_a = random_free_cell(a, rng), agent_b = random_free_cell(b, rng);
      const std::uint64_t seed = rng.next();
      const bool equal_before = a.obstacles() == b.obstacles();
      a.change(6, agent_a, seed);
      b.change(6, agent_b, seed);
      if (!equal_before) {
        a = b;  // start the next trial from equal worlds
        continue;
      }
      if (a.obstacles() == b.obstacles()) {
        ++same;
        continue;
      }
      EXPECT_TRUE(a.obstacle(agent_b) || b.obstacle(agent_a))
          << "world " << world << " step " << step;
      a = b;
    }
  }
  // Six movers over ~330 free cells: a mover meets one of two agent cells in well under 10 %.
  EXPECT_GT(same, trials * 8 / 10) << same << " of " << trials;
}

// Every method at the same world seed meets the same world: the same initial obstacles, and
// after the first change (the agent still on the start cell in every run) the same again.
TEST(sim_variants, EveryMethodMeetsTheSameWorld) {
  SimConfig c;
  for (const Placement placement : {Placement::corners, Placement::centre, Placement::random}) {
    c.placement = placement;
    std::vector<std::vector<Cell>> initial, first;
    std::vector<Cell> starts;
    for (const char* name : {"no-indiff-1", "median-after", "one-of-result"}) {
      Episode e(c, method_by_name(name), 25, {99, static_cast<std::uint64_t>(name[0] + name[1])});
      initial.push_back(e.world().obstacles());
      starts.push_back(intervote::sim::cell_of(e.agent().position));
      e.step();
      first.push_back(e.world().obstacles());
    }
    for (std::size_t i = 1; i < initial.size(); ++i) {
      EXPECT_EQ(initial[i], initial[0]);
      EXPECT_EQ(first[i], first[0]);
      EXPECT_EQ(starts[i], starts[0]);
    }
    // Another world seed, another world.
    EXPECT_NE(Episode(c, method_by_name("no-indiff-1"), 25, {100, 1}).world().obstacles(),
              initial[0]);
  }
}

// Over whole runs of two methods the worlds stay equal on most steps both runs live through.
TEST(sim_variants, WorldsStayMostlyEqualAcrossMethods) {
  const SimConfig c;
  std::size_t equal = 0, compared = 0, differing = 0, most = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    std::vector<std::vector<std::vector<Cell>>> worlds(2);
    const char* names[] = {"no-indiff-2", "median-before"};
    for (int m = 0; m < 2; ++m) {
      const StepObserver observe = [&](const StepRecord& s) {
        worlds[m].push_back(s.world->obstacles());
      };
      intervote::sim::run_episode(c, method_by_name(names[m]), 10, 0, {seed, seed + 7 * m},
                                  &observe);
    }
    const std::size_t n = std::min(worlds[0].size(), worlds[1].size());
    for (std::size_t t = 0; t < n; ++t, ++compared) {
      const auto a = as_set(worlds[0][t]), b = as_set(worlds[1][t]);
      std::vector<std::pair<int, int>> only_a;
      std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(only_a));
      differing += only_a.size();
      most = std::max(most, only_a.size());
      equal += only_a.empty() ? 1 : 0;
    }
  }
  ASSERT_GT(compared, 100u);
  // Measured: 110 of 197 steps alike, 0.6 of 110 obstacles elsewhere on average, 4 at most.
  EXPECT_GT(equal, compared / 3) << equal << " of " << compared;
  EXPECT_LT(static_cast<double>(differing) / static_cast<double>(compared), 3.0);
  EXPECT_LE(most, 11u);
}

TEST(sim_variants, RandomPlacementKeepsItsDistanceAndUsesTheStream) {
  SimConfig c;
  c.placement = Placement::random;
  std::set<std::pair<int, int>> starts;
  for (const Edge edge : {Edge::invisible, Edge::wrap}) {
    c.edge = edge;
    for (std::uint64_t s = 0; s < 200; ++s) {
      Rng rng(s);
      const auto ends = intervote::sim::place(c, rng);
      const Vec2 d = intervote::sim::offset(c, centre(ends.start), centre(ends.target));
      EXPECT_GE(std::hypot(d.x, d.y), 12.0);
      EXPECT_NE(ends.start, ends.target);
      starts.insert({ends.start.x, ends.start.y});
      Rng again(s);
      EXPECT_EQ(intervote::sim::place(c, again), ends);
    }
  }
  EXPECT_GT(starts.size(), 100u);  // spread over the grid, not a few fixed cells
  // The fixed placements draw nothing.
  c.placement = Placement::centre;
  Rng rng(1);
  const auto ends = intervote::sim::place(c, rng);
  EXPECT_EQ(ends.start, (Cell{4, 10}));
  EXPECT_EQ(ends.target, (Cell{16, 10}));
  // An episode's start and target are the drawn ones, the target free and the agent on the start.
  c.placement = Placement::random;
  c.edge = Edge::invisible;
  const Episode e(c, method_by_name("median-before"), 5, {5, 5});
  EXPECT_FALSE(e.world().obstacle(intervote::sim::cell_of(e.agent().position)));
  EXPECT_FALSE(e.world().obstacle(e.world().target()));
  const Vec2 d = intervote::sim::offset(c, e.agent().position, centre(e.world().target()));
  EXPECT_GE(std::hypot(d.x, d.y), 12.0);
}

TEST(sim_variants, ATorusWrapsMovesPerceptionAndDistances) {
  // 5 × 4, an obstacle at (0, 1), target (2, 3), wrapping.
  const World w(5, 4, {2, 3}, {{0, 1}}, true);
  EXPECT_EQ(w.image(Cell{-1, 1}), (Cell{4, 1}));
  EXPECT_EQ(w.image(Cell{5, -1}), (Cell{0, 3}));
  EXPECT_TRUE(w.obstacle(Cell{5, 1}));  // the image of (0, 1)
  EXPECT_TRUE(w.obstacle(Cell{0, 5}));
  const Vec2 p = w.image(Vec2{-0.5, 1.5});
  EXPECT_EQ(p.x, 4.5);
  EXPECT_EQ(p.y, 1.5);
  EXPECT_EQ(w.image(Vec2{-1e-300, 0.5}).x, 0.0);  // rounds to 5, which is 0 on the torus
  // From (4.5, 1.5), the obstacle lies one cell east across the edge: perceived as (5, 1), and
  // 0.5 away.
  EXPECT_EQ(w.perceive({4.5, 1.5}, 1.2, false), (std::vector<Cell>{{5, 1}}));
  EXPECT_DOUBLE_EQ(w.clearance({4.5, 1.5}), 0.5);
  // Without wrapping it is not seen, and the nearest point of the cell is 4 away.
  const World flat(5, 4, {2, 3}, {{0, 1}});
  EXPECT_TRUE(flat.perceive({4.5, 1.5}, 1.2, false).empty());
  EXPECT_DOUBLE_EQ(flat.clearance({4.5, 1.5}), 3.5);
  // A move east off the grid comes back on the west side, onto the obstacle: blocked; north off
  // the grid from (3.5, 3.5) lands on (3, 0).
  Vec2 to;
  EXPECT_EQ(intervote::sim::try_move(w, {4.5, 1.5}, 1, 90, to), Lock::blocked);
  ASSERT_EQ(intervote::sim::try_move(w, {3.5, 3.5}, 1, 0, to), Lock::none);
  EXPECT_DOUBLE_EQ(to.x, 3.5);
  EXPECT_NEAR(to.y, 0.5, 1e-12);
  EXPECT_EQ(intervote::sim::try_move(flat, {3.5, 3.5}, 1, 0, to), Lock::blocked);
  // The goal bearing takes the short way round: from (0.5, 0.5) to (4, 0)'s centre is west.
  SimConfig c;
  c.width = 5;
  c.height = 4;
  c.edge = Edge::wrap;
  EXPECT_DOUBLE_EQ(intervote::sim::goal_bearing(c, {0.5, 0.5}, {4, 0}), 270);
  c.edge = Edge::invisible;
  EXPECT_DOUBLE_EQ(intervote::sim::goal_bearing(c, {0.5, 0.5}, {4, 0}), 90);
}

TEST(sim_variants, EveryVariantRunsToTheEnd) {
  for (const Edge edge : {Edge::invisible, Edge::obstacle, Edge::wrap})
    for (const Placement placement : {Placement::corners, Placement::centre, Placement::random}) {
      SimConfig c;
      c.edge = edge;
      c.placement = placement;
      std::size_t steps = 0;
      const StepObserver observe = [&](const StepRecord& s) {
        ++steps;
        // The agent is always on the grid, on a free cell.
        ASSERT_TRUE(s.world->on_grid(s.position));
        ASSERT_FALSE(s.world->obstacle(intervote::sim::cell_of(s.position)));
      };
      const auto r =
          intervote::sim::run_episode(c, method_by_name("median-before"), 10, 0, {3, 4}, &observe);
      EXPECT_EQ(r.steps, steps);
      EXPECT_EQ(r.world_seed, 3u);
      EXPECT_EQ(r.seed, 4u);
      EXPECT_GT(r.decision_cpu_us_median, 0);
    }
}

TEST(sim_variants, AGivenWorldMustFitTheConfig) {
  SimConfig c;
  c.placement = Placement::random;
  const World w(21, 21, {20, 20}, {});
  EXPECT_THROW(Episode(c, method_by_name("median-before"), 0, {1, 1}, w), InputError);
  c.placement = Placement::corners;
  c.edge = Edge::wrap;
  EXPECT_THROW(Episode(c, method_by_name("median-before"), 0, {1, 1}, w), InputError);
}

}  // namespace
