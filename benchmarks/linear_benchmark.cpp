// Linear restrictions (intervote::linear, polytope regions) against their box and polygon twins
// in the paper-sized decision of paper_situation.hpp (speed [0, 3] x heading [0, 360), GoFast,
// TowardGoal, Inertia, 3 AvoidObstacle, 64 situations):
//   decide/<preset>/sector/{box,linear,polygon}    the paper's box in each form (as half-spaces
//                                                  it is that box: the box path decides)
//   decide/<preset>/coupled/{box,linear,polygon}   the sector narrowing with speed (a convex
//                                                  hexagon); its box twin is the paper's box
//   apply/coupled/{linear,polygon}                 one hexagon forbidden from a box alternative
// What is measured and the figures: docs/benchmarks.md.

#include <benchmark/benchmark.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "coupled_sector.hpp"
#include "intervote/cgal/polygon_restriction.hpp"
#include "intervote/linear/linear_restriction.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/region/box_region.hpp"
#include "paper_situation.hpp"
#include "sector_polygon.hpp"

namespace {

namespace iv = intervote;
using iv::bench::AllocationCount;
using iv::bench::Obstacle;
using iv::bench::paper_domain;
using iv::bench::Situation;
using iv::cgal::PolygonRestriction;
using iv::linear::HalfSpace;
using iv::linear::LinearRestriction;
using Ring = PolygonRestriction::Ring;

using iv::bench::coupled_ring;
using iv::bench::forbid_linear;

// The paper's box as half-spaces: speed >= near, the sector's headings (through the seam: two
// restrictions, each a box).
std::vector<iv::RestrictionPtr> sector_linear(const Obstacle& o) {
  const double lo = o.bearing - o.half, hi = o.bearing + o.half;
  std::vector<iv::RestrictionPtr> out;
  for (double shift : {-360.0, 0.0, 360.0}) {
    if (hi + shift <= 0 || lo + shift >= 360) continue;
    out.push_back(std::make_shared<LinearRestriction>(
        paper_domain(),
        std::vector<HalfSpace>{{{{"speed", -1}}, -o.near},
                               {{{"heading", -1}}, -(lo + shift)},
                               {{{"heading", 1}}, hi + shift}},
        LinearRestriction::Mode::forbid));
  }
  return out;
}

enum class Set { sector, coupled };
enum class Kind { box, linear, polygon };

// The paper's situations, each AvoidObstacle forbidding its obstacle's set as `kind`.
std::vector<Situation> situations(Set set, Kind kind) {
  std::vector<Obstacle> obstacles;
  std::vector<Situation> sits = iv::bench::make_situations(false, [&](const Obstacle& o) {
    obstacles.push_back(o);
    return iv::RestrictionPtr();
  });
  iv::bench::restrict_obstacles(sits, obstacles, [&](const Obstacle& o) {
    if (kind == Kind::box) return std::vector<iv::RestrictionPtr>{iv::bench::sector_box(o)};
    if (kind == Kind::polygon)
      return std::vector<iv::RestrictionPtr>{set == Set::sector ? iv::bench::sector_polygon(o)
                                                                : iv::bench::coupled_polygon(o)};
    return set == Set::sector ? sector_linear(o) : forbid_linear(coupled_ring(o));
  });
  return sits;
}

void bm_decide(benchmark::State& state, const std::string& preset, Set set, Kind kind) {
  const std::vector<Situation> sits = situations(set, kind);
  const iv::ActionSelector selector(paper_domain(), iv::preset(preset));
  iv::bench::report_agenda(state, selector, sits);
  const AllocationCount allocations;
  iv::bench::time_decisions(state, selector, sits);
  allocations.report(state);
}

void bm_apply(benchmark::State& state, Kind kind) {
  Obstacle o;
  o.bearing = 45;
  o.near = 1;
  o.half = 30;
  const std::vector<iv::RestrictionPtr> rs =
      kind == Kind::linear ? forbid_linear(coupled_ring(o))
                           : std::vector<iv::RestrictionPtr>{iv::bench::coupled_polygon(o)};
  const iv::RegionPtr a = std::make_shared<iv::BoxRegion>(paper_domain(), iv::Box{{0, 3}, {0, 90}});
  const AllocationCount allocations;
  for (auto _ : state) {
    iv::RegionPtr out = a;
    for (const auto& r : rs)
      out = r->apply(out);
    for (const iv::RegionPtr& p : out->pieces()) {
      iv::Box h = p->hull();
      benchmark::DoNotOptimize(h);
    }
    benchmark::DoNotOptimize(out);
  }
  allocations.report(state);
}

const char* name(Kind k) {
  return k == Kind::box ? "box" : k == Kind::linear ? "linear" : "polygon";
}

template <class F>
void add(const std::string& n, F f) {
  benchmark::RegisterBenchmark(n.c_str(), std::move(f))->Unit(benchmark::kMicrosecond);
}

[[maybe_unused]] const bool kRegistered = [] {
  for (Kind kind : {Kind::linear, Kind::polygon})
    add(std::string("apply/coupled/") + name(kind),
        [kind](benchmark::State& st) { bm_apply(st, kind); });
  for (const char* preset : {"median-after", "one-of-result"})
    for (Set set : {Set::sector, Set::coupled})
      for (Kind kind : {Kind::box, Kind::linear, Kind::polygon}) {
        if (set == Set::coupled && kind == Kind::box) continue;  // sector/box is its twin
        const std::string p = preset;
        add("decide/" + p + (set == Set::sector ? "/sector/" : "/coupled/") + name(kind),
            [p, set, kind](benchmark::State& st) { bm_decide(st, p, set, kind); });
      }
  return true;
}();

}  // namespace
