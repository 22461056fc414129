// Decision time over the number of behaviours: 2, 4, …, 256 paper-like behaviours (GoFast,
// TowardGoal, Inertia, then AvoidObstacle behaviours, paper_situation.hpp), each obstacle
// forbidding its sector as a box or as the same set in an exact polygon (intervote::cgal).
// benchmarks/run fits the growth exponent; figures in docs/benchmarks.md.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "intervote/pipeline/action_selector.hpp"
#include "intervote/pipeline/options.hpp"
#include "paper_situation.hpp"
#include "sector_polygon.hpp"

namespace {

namespace iv = intervote;
using iv::bench::Situation;

std::vector<Situation> situations(std::size_t behaviors, bool polygon) {
  iv::Rng rng(iv::bench::kSituationSeed);
  const iv::bench::ObstacleRestriction forbid =
      polygon ? iv::bench::ObstacleRestriction(iv::bench::sector_polygon)
              : iv::bench::ObstacleRestriction(iv::bench::sector_box);
  std::vector<Situation> out;
  for (std::size_t i = 0; i < iv::bench::kSituations; ++i) {
    Situation s = iv::bench::make_situation(rng, false, forbid, behaviors > 3 ? behaviors - 3 : 0);
    s.behaviors.resize(behaviors);  // 2: GoFast and TowardGoal
    out.push_back(std::move(s));
  }
  return out;
}

void bm_scale(benchmark::State& state, bool polygon) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<Situation> sits = situations(n, polygon);
  const iv::ActionSelector selector(iv::bench::paper_domain(), iv::preset("median-after"));
  iv::bench::report_agenda(state, selector, sits);
  state.counters["behaviors"] = static_cast<double>(n);
  iv::bench::time_decisions(state, selector, sits);
}

BENCHMARK_CAPTURE(bm_scale, box, false)->RangeMultiplier(2)->Range(2, 256);
BENCHMARK_CAPTURE(bm_scale, polygon, true)->RangeMultiplier(2)->Range(2, 256);

}  // namespace
