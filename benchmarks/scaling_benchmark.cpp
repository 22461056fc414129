// Decision time over the number of behaviours: 2, 4, …, 256 paper-like behaviours (GoFast,
// TowardGoal, Inertia, then AvoidObstacle behaviours, paper_situation.hpp), each obstacle
// forbidding its sector as a box or as the same set in an exact polygon (intervote::cgal), or
// the sector narrowing with speed (coupled_sector.hpp) as a polygon or as linear half-spaces.
// benchmarks/run fits the growth exponent; figures in docs/benchmarks.md.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "coupled_sector.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/pipeline/options.hpp"
#include "paper_situation.hpp"
#include "sector_polygon.hpp"

namespace {

namespace iv = intervote;
using iv::bench::Situation;

enum class Kind { box, polygon, coupled_polygon, coupled_linear };

std::vector<Situation> situations(std::size_t behaviors, Kind kind) {
  iv::Rng rng(iv::bench::kSituationSeed);
  std::vector<iv::bench::Obstacle> obstacles;
  const iv::bench::ObstacleRestriction record = [&](const iv::bench::Obstacle& o) {
    obstacles.push_back(o);
    return iv::RestrictionPtr();
  };
  std::vector<Situation> out;
  for (std::size_t i = 0; i < iv::bench::kSituations; ++i) {
    Situation s = iv::bench::make_situation(rng, false, record, behaviors > 3 ? behaviors - 3 : 0);
    s.behaviors.resize(behaviors);  // 2: GoFast and TowardGoal
    out.push_back(std::move(s));
  }
  iv::bench::restrict_obstacles(out, obstacles, [kind](const iv::bench::Obstacle& o) {
    switch (kind) {
      case Kind::box:
        return std::vector<iv::RestrictionPtr>{iv::bench::sector_box(o)};
      case Kind::polygon:
        return std::vector<iv::RestrictionPtr>{iv::bench::sector_polygon(o)};
      case Kind::coupled_polygon:
        return std::vector<iv::RestrictionPtr>{iv::bench::coupled_polygon(o)};
      case Kind::coupled_linear:
        break;
    }
    return iv::bench::forbid_linear(iv::bench::coupled_ring(o));
  });
  return out;
}

void bm_scale(benchmark::State& state, Kind kind) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<Situation> sits = situations(n, kind);
  const iv::ActionSelector selector(iv::bench::paper_domain(), iv::preset("median-after"));
  iv::bench::report_agenda(state, selector, sits);
  state.counters["behaviors"] = static_cast<double>(n);
  iv::bench::time_decisions(state, selector, sits);
}

BENCHMARK_CAPTURE(bm_scale, box, Kind::box)->RangeMultiplier(2)->Range(2, 256);
BENCHMARK_CAPTURE(bm_scale, polygon, Kind::polygon)->RangeMultiplier(2)->Range(2, 256);
// The coupled sector fragments the agenda as peeled polytopes: past 64 behaviours the linear
// route holds more than the agenda cap of 100000 parts (docs/benchmarks.md).
BENCHMARK_CAPTURE(bm_scale, coupled_polygon, Kind::coupled_polygon)
    ->RangeMultiplier(2)
    ->Range(2, 64);
BENCHMARK_CAPTURE(bm_scale, coupled_linear, Kind::coupled_linear)
    ->RangeMultiplier(2)
    ->Range(2, 64);

}  // namespace
