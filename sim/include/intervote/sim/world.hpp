#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "intervote/sim/grid.hpp"

namespace intervote {
class Rng;
}

namespace intervote::sim {

struct SimConfig;
struct Endpoints;

// The grid of the paper's experiment (§4.3): width × height unit patches, obstacle cells and a
// target cell; with `wrap` a torus (its edges join: off-grid cells and points are their images
// on the grid). The agent is not part of the world; the operations that must keep clear of it
// take its cell.
class World {
 public:
  // Throws InputError when a cell lies off the grid, an obstacle is given twice or sits on the
  // target.
  World(int width, int height, Cell target, std::vector<Cell> obstacles, bool wrap = false);
  // config.obstacle_count() obstacles on distinct random cells, never the start or the target;
  // wraps when config.edge does.
  static World random(const SimConfig& config, const Endpoints& ends, Rng& rng);

  int width() const { return width_; }
  int height() const { return height_; }
  Cell target() const { return target_; }
  bool on_grid(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  bool on_grid(Vec2 p) const;
  bool wraps() const { return wrap_; }
  // The image on the grid of an off-grid cell or point (itself when on the grid or when the
  // world does not wrap).
  Cell image(Cell c) const;
  Vec2 image(Vec2 p) const;
  // Whether c is an obstacle (off the grid: false, or its image's when the world wraps).
  bool obstacle(Cell c) const;
  const std::vector<Cell>& obstacles() const { return obstacles_; }
  // The distance from p to the nearest obstacle cell, each the closed unit square
  // [x, x+1] × [y, y+1] (0 on its boundary; across the edges when the world wraps); +infinity
  // when there is no obstacle.
  double clearance(Vec2 p) const;

  // The environment's change (§4.3): exactly `count` distinct obstacles move, each to a distinct
  // cell that was free before the change and is neither `agent` nor the target. Throws
  // InputError("rate", ...) when there are fewer such cells than `count` or fewer obstacles.
  // Which obstacles move is drawn from `seed` alone; each mover then draws its cell from a
  // stream of its own (seed, obstacle index), rejecting cells that are not allowed and drawing
  // again, so worlds that differ only in the agent's cell differ only in the obstacles whose
  // draw met one agent's cell (common random numbers across methods).
  void change(std::size_t count, Cell agent, std::uint64_t seed);

  // The obstacle cells whose centre lies within `radius` of p, row by row (y, then x) from the
  // bottom left; with `edge_obstacles`, also the cells off the grid within the radius. When the
  // world wraps, an off-grid cell is an obstacle when its image is, and is reported where it
  // lies as seen from p (off the grid), so restrictions read it as a neighbour.
  std::vector<Cell> perceive(Vec2 p, double radius, bool edge_obstacles) const;

 private:
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }

  int width_;
  int height_;
  Cell target_;
  bool wrap_;
  std::vector<Cell> obstacles_;
  std::vector<char> occupied_;  // one flag per cell, row-major
};

// The number of obstacles that move at a change rate (percent): round(rate / 100 × obstacles).
std::size_t moving_obstacles(double rate, std::size_t obstacles);

}  // namespace intervote::sim
