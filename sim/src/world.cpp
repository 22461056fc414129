#include "intervote/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "intervote/error.hpp"
#include "intervote/random.hpp"
#include "intervote/sim/config.hpp"

namespace intervote::sim {

namespace {

std::string cell_name(Cell c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}

// Moves the first k entries of v to k distinct uniform picks (partial Fisher-Yates).
template <class T>
void pick_front(std::vector<T>& v, std::size_t k, Rng& rng) {
  for (std::size_t i = 0; i < k; ++i)
    std::swap(v[i], v[i + rng.index(v.size() - i)]);
}

}  // namespace

World::World(int width, int height, Cell target, std::vector<Cell> obstacles)
    : width_(width), height_(height), target_(target), obstacles_(std::move(obstacles)) {
  if (width < 1 || height < 1) throw InputError("world", "needs at least one cell");
  if (!on_grid(target))
    throw InputError("target", "cell " + cell_name(target) + " is off the grid");
  occupied_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  for (const Cell& c : obstacles_) {
    if (!on_grid(c)) throw InputError("obstacles", "cell " + cell_name(c) + " is off the grid");
    if (c == target) throw InputError("obstacles", "an obstacle on the target");
    if (occupied_[index(c)]) throw InputError("obstacles", "cell " + cell_name(c) + " twice");
    occupied_[index(c)] = 1;
  }
}

World World::random(const SimConfig& config, Rng& rng) {
  const Cell start = config.start_cell(), target = config.target_cell();
  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>(config.width) * static_cast<std::size_t>(config.height));
  for (int y = 0; y < config.height; ++y)
    for (int x = 0; x < config.width; ++x)
      if (Cell c{x, y}; c != start && c != target) cells.push_back(c);
  const std::size_t n = config.obstacle_count();
  if (n > cells.size()) throw InputError("obstacle_share", "more obstacles than free cells");
  pick_front(cells, n, rng);
  cells.resize(n);
  return World(config.width, config.height, target, std::move(cells));
}

bool World::on_grid(Vec2 p) const {
  // Written so that NaN is off the grid.
  return p.x >= 0 && p.y >= 0 && p.x < width_ && p.y < height_;
}

bool World::obstacle(Cell c) const {
  return on_grid(c) && occupied_[index(c)] != 0;
}

double World::clearance(Vec2 p) const {
  double least = std::numeric_limits<double>::infinity();
  for (const Cell& c : obstacles_)
    least = std::min(least, near_distance(p, c));
  return least;
}

void World::change(std::size_t count, Cell agent, Rng& rng) {
  if (count == 0) return;
  if (count > obstacles_.size())
    throw InputError("rate", std::to_string(count) + " obstacles to move, the world has " +
                                 std::to_string(obstacles_.size()));
  // Destinations are drawn among the cells free before the change, so every chosen obstacle
  // really moves and none lands on another's old or new cell.
  std::vector<Cell> free;
  free.reserve(occupied_.size() - obstacles_.size());
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      if (Cell c{x, y}; !occupied_[index(c)] && c != agent && c != target_) free.push_back(c);
  if (count > free.size())
    throw InputError("rate", std::to_string(count) + " obstacles to move, only " +
                                 std::to_string(free.size()) + " free cells");
  std::vector<std::size_t> which(obstacles_.size());
  std::iota(which.begin(), which.end(), std::size_t{0});
  pick_front(which, count, rng);
  pick_front(free, count, rng);
  for (std::size_t i = 0; i < count; ++i) {
    Cell& o = obstacles_[which[i]];
    occupied_[index(o)] = 0;
    o = free[i];
    occupied_[index(o)] = 1;
  }
}

std::vector<Cell> World::perceive(Vec2 p, double radius, bool edge) const {
  std::vector<Cell> out;
  const int x0 = static_cast<int>(std::floor(p.x - radius)),
            x1 = static_cast<int>(std::floor(p.x + radius));
  const int y0 = static_cast<int>(std::floor(p.y - radius)),
            y1 = static_cast<int>(std::floor(p.y + radius));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Cell c{x, y};
      if (!(on_grid(c) ? obstacle(c) : edge)) continue;
      if (distance(p, centre(c)) <= radius) out.push_back(c);
    }
  }
  return out;
}

std::size_t moving_obstacles(double rate, std::size_t obstacles) {
  // rate × n is exact for the usual rates, so a half (5% of 110) rounds up as written.
  if (!std::isfinite(rate) || rate < 0 || rate > 100)
    throw InputError("rate", "must be a percentage in [0, 100]");
  return static_cast<std::size_t>(std::llround(rate * static_cast<double>(obstacles) / 100));
}

}  // namespace intervote::sim
