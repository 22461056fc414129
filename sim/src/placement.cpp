#include "intervote/sim/placement.hpp"

#include <cmath>
#include <vector>

#include "intervote/error.hpp"
#include "intervote/random.hpp"

namespace intervote::sim {

namespace {

double cell_distance(const SimConfig& c, Cell a, Cell b) {
  const Vec2 d = offset(c, centre(a), centre(b));
  return std::hypot(d.x, d.y);
}

// The cells at least d from `from`, row by row.
std::vector<Cell> far_cells(const SimConfig& c, Cell from, double d) {
  std::vector<Cell> out;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x)
      if (const Cell cell{x, y}; cell != from && cell_distance(c, from, cell) >= d)
        out.push_back(cell);
  return out;
}

}  // namespace

Endpoints place(const SimConfig& config, Rng& rng) {
  if (config.placement != Placement::random) return {config.start_cell(), config.target_cell()};
  const double d = config.placement_min_distance.value_or(kPlacementMinDistance);
  // A start is eligible when some cell lies far enough from it; the farthest cell from a start
  // is a corner (or, across wrapping edges, the opposite point), so test that one cell only.
  std::vector<Cell> starts;
  for (int y = 0; y < config.height; ++y)
    for (int x = 0; x < config.width; ++x) {
      const Cell s{x, y};
      const Cell far =
          config.edge == Edge::wrap
              ? Cell{(x + config.width / 2) % config.width, (y + config.height / 2) % config.height}
              : Cell{x < config.width / 2 ? config.width - 1 : 0,
                     y < config.height / 2 ? config.height - 1 : 0};
      if (far != s && cell_distance(config, s, far) >= d) starts.push_back(s);
    }
  if (starts.empty())
    throw InputError("placement_min_distance", "no two cells of the grid lie that far apart");
  const Cell start = starts[rng.index(starts.size())];
  const std::vector<Cell> targets = far_cells(config, start, d);
  return {start, targets[rng.index(targets.size())]};
}

}  // namespace intervote::sim
