#include "intervote/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "intervote/error.hpp"
#include "intervote/random.hpp"
#include "intervote/sim/config.hpp"
#include "intervote/sim/placement.hpp"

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

World::World(int width, int height, Cell target, std::vector<Cell> obstacles, bool wrap)
    : width_(width),
      height_(height),
      target_(target),
      wrap_(wrap),
      obstacles_(std::move(obstacles)) {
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

World World::random(const SimConfig& config, const Endpoints& ends, Rng& rng) {
  const Cell start = ends.start, target = ends.target;
  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>(config.width) * static_cast<std::size_t>(config.height));
  for (int y = 0; y < config.height; ++y)
    for (int x = 0; x < config.width; ++x)
      if (Cell c{x, y}; c != start && c != target) cells.push_back(c);
  const std::size_t n = config.obstacle_count();
  if (n > cells.size()) throw InputError("obstacle_share", "more obstacles than free cells");
  pick_front(cells, n, rng);
  cells.resize(n);
  return World(config.width, config.height, target, std::move(cells), config.edge == Edge::wrap);
}

bool World::on_grid(Vec2 p) const {
  // Written so that NaN is off the grid.
  return p.x >= 0 && p.y >= 0 && p.x < width_ && p.y < height_;
}

Cell World::image(Cell c) const {
  if (!wrap_) return c;
  const auto mod = [](int v, int n) { return ((v % n) + n) % n; };
  return {mod(c.x, width_), mod(c.y, height_)};
}

Vec2 World::image(Vec2 p) const {
  if (!wrap_) return p;
  const auto mod = [](double v, double n) {
    const double r = v - n * std::floor(v / n);
    return r < n ? r : 0.0;  // a tiny negative v rounds to n, which is 0 on the torus
  };
  return {mod(p.x, width_), mod(p.y, height_)};
}

bool World::obstacle(Cell c) const {
  if (wrap_) c = image(c);
  return on_grid(c) && occupied_[index(c)] != 0;
}

double World::clearance(Vec2 p) const {
  double least = std::numeric_limits<double>::infinity();
  for (const Cell& c : obstacles_) {
    if (!wrap_) {
      least = std::min(least, near_distance(p, c));
      continue;
    }
    // The nearest of the cell's images in the eight neighbouring copies of the grid.
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        least = std::min(least, near_distance(p, {c.x + dx * width_, c.y + dy * height_}));
  }
  return least;
}

void World::change(std::size_t count, Cell agent, std::uint64_t seed) {
  if (count == 0) return;
  if (count > obstacles_.size())
    throw InputError("rate", std::to_string(count) + " obstacles to move, the world has " +
                                 std::to_string(obstacles_.size()));
  const bool agent_free = on_grid(agent) && !occupied_[index(agent)] && agent != target_;
  const std::size_t free =
      occupied_.size() - obstacles_.size() - 1 - (agent_free ? 1 : 0);  // the target is free
  if (count > free)
    throw InputError("rate", std::to_string(count) + " obstacles to move, only " +
                                 std::to_string(free) + " free cells");
  Rng rng(seed);
  std::vector<std::size_t> which(obstacles_.size());
  std::iota(which.begin(), which.end(), std::size_t{0});
  pick_front(which, count, rng);
  // Destinations are cells free before the change, so every chosen obstacle really moves and
  // none lands on another's old or new cell: old cells stay marked until all have drawn.
  const std::size_t cells = occupied_.size();
  std::vector<Cell> to(count);
  for (std::size_t i = 0; i < count; ++i) {
    Rng own(seed + 0x9e3779b97f4a7c15ULL * (which[i] + 1));
    const auto allowed = [&](Cell c) { return !occupied_[index(c)] && c != agent && c != target_; };
    bool found = false;
    // Free cells are most of the grid in the experiment: a few draws find one. A crowded grid
    // falls back to a uniform pick among the allowed cells, from the same stream.
    for (int attempt = 0; attempt < 64 && !found; ++attempt) {
      const std::size_t k = own.index(cells);
      const Cell c{static_cast<int>(k % static_cast<std::size_t>(width_)),
                   static_cast<int>(k / static_cast<std::size_t>(width_))};
      if (allowed(c)) {
        to[i] = c;
        found = true;
      }
    }
    if (!found) {
      std::vector<Cell> open;
      for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x)
          if (Cell c{x, y}; allowed(c)) open.push_back(c);
      to[i] = open[own.index(open.size())];
    }
    occupied_[index(to[i])] = 2;  // taken by this change
  }
  for (std::size_t i = 0; i < count; ++i) {
    Cell& o = obstacles_[which[i]];
    occupied_[index(o)] = 0;
    o = to[i];
  }
  for (std::size_t i = 0; i < count; ++i)
    occupied_[index(to[i])] = 1;
}

std::vector<Cell> World::perceive(Vec2 p, double radius, bool edge_obstacles) const {
  std::vector<Cell> out;
  const int x0 = static_cast<int>(std::floor(p.x - radius)),
            x1 = static_cast<int>(std::floor(p.x + radius));
  const int y0 = static_cast<int>(std::floor(p.y - radius)),
            y1 = static_cast<int>(std::floor(p.y + radius));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Cell c{x, y};
      if (!(on_grid(c) || wrap_ ? obstacle(c) : edge_obstacles)) continue;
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
