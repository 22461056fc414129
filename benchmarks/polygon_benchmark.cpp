// The cost of an exact polygon restriction (intervote::cgal, Polygon_set_2 on Epeck) against a box
// restriction: one restriction applied to one box alternative, and one paper-sized decision
// (paper_situation.hpp: speed [0, 3] x heading [0, 360), GoFast, TowardGoal, Inertia, 3
// AvoidObstacle) with the obstacles forbidden as boxes, as the same boxes given as polygons, and
// as hexagons. solver_benchmark.cpp compares every restriction kind.

#include <benchmark/benchmark.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "intervote/cgal/polygon_restriction.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "paper_situation.hpp"
#include "sector_polygon.hpp"

namespace {

namespace iv = intervote;
using iv::cgal::PolygonRestriction;
using Ring = PolygonRestriction::Ring;
using iv::bench::Situation;

const std::shared_ptr<const iv::Domain>& motion() {
  return iv::bench::paper_domain();
}

// The hexagon of the tests: [1, 2] x [30, 60] with two triangles of height 0.5 (area 45).
const Ring kHexagon{{1, 30}, {2, 30}, {2.5, 45}, {2, 60}, {1, 60}, {0.5, 45}};

iv::RegionPtr alternative() {
  return std::make_shared<iv::BoxRegion>(motion(), iv::Box{{0, 3}, {0, 90}});
}

std::shared_ptr<PolygonRestriction> hexagon(PolygonRestriction::Mode mode) {
  return std::make_shared<PolygonRestriction>(motion(),
                                              std::array<std::string, 2>{"speed", "heading"},
                                              kHexagon, std::vector<Ring>{}, mode);
}

// ---- One restriction applied to one box alternative ------------------------------------------

void BM_ApplyBoxForbid(benchmark::State& state) {
  const auto r = iv::BoxRestriction::from_bounds(
      motion(), {{"speed", {1, 2}}, {"heading", {30, 60}}}, iv::BoxRestriction::Mode::forbid);
  const iv::RegionPtr a = alternative();
  for (auto _ : state) {
    iv::RegionPtr out = r->apply(a);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_ApplyBoxForbid);

void BM_ApplyHexagonForbid(benchmark::State& state) {
  const auto r = hexagon(PolygonRestriction::Mode::forbid);
  const iv::RegionPtr a = alternative();
  for (auto _ : state) {
    iv::RegionPtr out = r->apply(a);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_ApplyHexagonForbid);

void BM_ApplyHexagonKeep(benchmark::State& state) {
  const auto r = hexagon(PolygonRestriction::Mode::keep);
  const iv::RegionPtr a = alternative();
  for (auto _ : state) {
    iv::RegionPtr out = r->apply(a);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_ApplyHexagonKeep);

// What the pipeline does with each alternative after restricting it: pieces and their hulls.
void BM_ApplyHexagonForbidThenSummarise(benchmark::State& state) {
  const auto r = hexagon(PolygonRestriction::Mode::forbid);
  const iv::RegionPtr a = alternative();
  for (auto _ : state) {
    const iv::RegionPtr out = r->apply(a);
    for (const iv::RegionPtr& p : out->pieces()) {
      iv::Box h = p->hull();
      benchmark::DoNotOptimize(h);
    }
  }
}
BENCHMARK(BM_ApplyHexagonForbidThenSummarise);

// ---- One paper-sized decision ------------------------------------------------------------------

enum class Obstacle { box, box_as_polygon, hexagon };

// The paper's situations (paper_situation.hpp), each obstacle forbidden in the given form.
std::vector<Situation> situations(Obstacle kind) {
  return iv::bench::make_situations(
      false, [kind](const iv::bench::Obstacle& o) -> iv::RestrictionPtr {
        if (kind == Obstacle::box) return iv::bench::sector_box(o);
        if (kind == Obstacle::box_as_polygon) return iv::bench::sector_polygon(o);
        // Headings as polygon coordinates unrolled from the bearing: the restriction maps them.
        const double lo = o.bearing - o.half, hi = o.bearing + o.half, near = o.near;
        // The coupled set: the sector narrows as the speed grows past the obstacle.
        return std::make_shared<PolygonRestriction>(
            motion(), std::array<std::string, 2>{"speed", "heading"},
            Ring{{near, o.bearing - 0.6 * o.half},
                 {near + 0.3, lo},
                 {3, o.bearing - o.half / 2},
                 {3, o.bearing + o.half / 2},
                 {near + 0.3, hi},
                 {near, o.bearing + 0.6 * o.half}},
            std::vector<Ring>{}, PolygonRestriction::Mode::forbid);
      });
}

void BM_Decide(benchmark::State& state, Obstacle kind) {
  const std::vector<Situation> sits = situations(kind);
  const iv::ActionSelector selector(motion(), iv::preset("median-after"));
  iv::bench::report_agenda(state, selector, sits);
  iv::bench::time_decisions(state, selector, sits);
}
BENCHMARK_CAPTURE(BM_Decide, box, Obstacle::box);
BENCHMARK_CAPTURE(BM_Decide, box_as_polygon, Obstacle::box_as_polygon);
BENCHMARK_CAPTURE(BM_Decide, hexagon, Obstacle::hexagon);

}  // namespace
