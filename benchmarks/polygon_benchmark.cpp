// The cost of an exact polygon restriction (intervote::cgal, Polygon_set_2 on Epeck) against a box
// restriction: one restriction applied to one box alternative, and one paper-sized decision
// (speed [0, 3] x heading [0, 360), GoFast, TowardGoal, Inertia, 3 AvoidObstacle) with the
// obstacles forbidden as boxes, as the same boxes given as polygons, and as hexagons.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "intervote/action_selector.hpp"
#include "intervote/box_region.hpp"
#include "intervote/box_restriction.hpp"
#include "intervote/cgal/polygon_restriction.hpp"
#include "intervote/random.hpp"

namespace {

namespace iv = intervote;
using iv::cgal::PolygonRestriction;
using Ring = PolygonRestriction::Ring;

const std::shared_ptr<const iv::Domain>& motion() {
  static const auto d = std::make_shared<const iv::Domain>(
      std::vector<iv::Component>{{"speed", 0.0, 3.0, false}, {"heading", 0.0, 360.0, true}});
  return d;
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

double wrap_degrees(double x) {
  x = std::fmod(x, 360.0);
  return x < 0.0 ? x + 360.0 : x;
}

iv::Alternative alt(const std::vector<std::pair<std::string, iv::Interval>>& bounds) {
  return iv::Alternative::from_bounds(*motion(), bounds);
}

struct Situation {
  std::vector<iv::Behavior> behaviors;
  iv::Point current;
};

std::vector<Situation> situations(Obstacle kind) {
  iv::Rng rng(2011);
  std::vector<Situation> out;
  for (int s = 0; s < 8; ++s) {
    const double speed = rng.uniform(0.5, 2.5), heading = rng.uniform(0.0, 360.0);
    const double goal = rng.uniform(0.0, 360.0);
    Situation sit;
    sit.current = {speed, heading};
    sit.behaviors.push_back({"GoFast", {alt({{"speed", {1.0, 3.0}}})}, {}});
    sit.behaviors.push_back(
        {"TowardGoal",
         {alt({{"speed", {speed, speed}},
               {"heading", {wrap_degrees(goal - 10), wrap_degrees(goal + 10)}}})},
         {}});
    sit.behaviors.push_back(
        {"Inertia",
         {alt({{"speed", {std::max(0.0, speed - 0.1), std::min(3.0, speed + 0.1)}},
               {"heading", {wrap_degrees(heading - 5), wrap_degrees(heading + 5)}}})},
         {}});
    for (int k = 0; k < 3; ++k) {
      const double bearing = rng.uniform(0.0, 360.0), near = rng.uniform(0.5, 2.0);
      const double half = std::atan2(0.5, near) * 180.0 / std::numbers::pi + 5.0;
      iv::Behavior avoid{
          "AvoidObstacle" + std::to_string(k),
          {alt({{"speed", {0.0, speed}},
                {"heading", {wrap_degrees(bearing + half), wrap_degrees(bearing + half + 60)}}})},
          {}};
      // Headings as polygon coordinates unrolled from the bearing: the restriction maps them.
      const double lo = bearing - half, hi = bearing + half;
      if (kind == Obstacle::box) {
        avoid.restrictions.push_back(iv::BoxRestriction::from_bounds(
            motion(), {{"heading", {wrap_degrees(lo), wrap_degrees(hi)}}, {"speed", {near, 3.0}}},
            iv::BoxRestriction::Mode::forbid));
      } else if (kind == Obstacle::box_as_polygon) {
        avoid.restrictions.push_back(std::make_shared<PolygonRestriction>(
            motion(), std::array<std::string, 2>{"speed", "heading"},
            Ring{{near, lo}, {3, lo}, {3, hi}, {near, hi}}, std::vector<Ring>{},
            PolygonRestriction::Mode::forbid));
      } else {
        // The coupled set: the sector narrows as the speed grows past the obstacle.
        avoid.restrictions.push_back(std::make_shared<PolygonRestriction>(
            motion(), std::array<std::string, 2>{"speed", "heading"},
            Ring{{near, bearing - 0.6 * half},
                 {near + 0.3, lo},
                 {3, bearing - half / 2},
                 {3, bearing + half / 2},
                 {near + 0.3, hi},
                 {near, bearing + 0.6 * half}},
            std::vector<Ring>{}, PolygonRestriction::Mode::forbid));
      }
      sit.behaviors.push_back(std::move(avoid));
    }
    out.push_back(std::move(sit));
  }
  return out;
}

void BM_Decide(benchmark::State& state, Obstacle kind) {
  const std::vector<Situation> sits = situations(kind);
  const iv::ActionSelector selector(motion(), iv::preset("median-after"));
  double agenda = 0;
  for (const Situation& s : sits)
    agenda += static_cast<double>(selector.decide(s.behaviors, s.current).agenda.size());
  state.counters["agenda"] = agenda / static_cast<double>(sits.size());
  std::size_t i = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    iv::Decision d = selector.decide(sits[i].behaviors, sits[i].current, seed++);
    benchmark::DoNotOptimize(d);
    i = (i + 1) % sits.size();
  }
}
BENCHMARK_CAPTURE(BM_Decide, box, Obstacle::box);
BENCHMARK_CAPTURE(BM_Decide, box_as_polygon, Obstacle::box_as_polygon);
BENCHMARK_CAPTURE(BM_Decide, hexagon, Obstacle::hexagon);

}  // namespace
