// Every restriction kind on the same forbidden sets (docs/design.md §4): box (core), polygon
// (intervote::cgal, Polygon_set_2 on Epeck), nonlinear (intervote::nlopt::PredicateRestriction
// from an expression, through the core's paving) and polygonised nonlinear (the same predicate
// through nlopt::polygonise into a cgal::PolygonRestriction).
//   build/<set>/<step>         the one-off cost of making a restriction
//   apply/<set>/<kind>         one restriction applied to the whole domain as an alternative,
//                              and apply+hull/... with the pieces' hulls the vote needs
//   decide/<preset>/<set>/<kind>  a paper-sized decision (paper_situation.hpp)
// What is measured and the figures: docs/benchmarks.md.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "allocation_counter.hpp"
#include "intervote/cgal/polygon_restriction.hpp"
#include "intervote/nlopt/polygonise.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "paper_situation.hpp"

namespace {

namespace iv = intervote;
using iv::bench::AllocationCount;
using iv::bench::Obstacle;
using iv::bench::paper_domain;
using iv::bench::Situation;
using iv::cgal::PolygonRestriction;
using iv::nlopt::PredicateRestriction;
using Ring = PolygonRestriction::Ring;

// polygonise's grid: 1/128 of each side of the domain (0.023 speed x 2.8 degrees), its default;
// the coarse variant 1/32 (0.094 speed x 11.25 degrees).
constexpr double kTolerance = 1.0 / 128;
constexpr double kCoarseTolerance = 1.0 / 32;
const std::array<std::string, 2> kOver{"speed", "heading"};

// The whole domain, speed [0, 3] x heading [0, 360): the alternative of apply/..., and the box
// polygonise samples.
iv::Box domain_box() {
  return iv::Box{iv::whole((*paper_domain())[0]), iv::whole((*paper_domain())[1])};
}

std::string number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

// ---- One forbidden set in the forms it has -----------------------------------------------------

struct ForbiddenSet {
  iv::RestrictionPtr box;       // the set as a box restriction, when it is a box (or the paper's)
  std::optional<Ring> polygon;  // the set as a polygon, when it is one
  std::string predicate;        // the set as a predicate over speed and heading
};

// The paper's box: the obstacle's sector x speed [near, 3], each form.
ForbiddenSet sector(const Obstacle& o) {
  const double lo = o.bearing - o.half, hi = o.bearing + o.half;
  const std::string b = number(o.bearing);
  return {iv::bench::sector_box(o), Ring{{o.near, lo}, {3, lo}, {3, hi}, {o.near, hi}},
          "speed >= " + number(o.near) + " && min(abs(heading - " + b + "), 360 - abs(heading - " +
              b + ")) <= " + number(o.half)};
}

// The exact set of the simulator's AvoidObstacle (src/sim/exact_restriction.cpp): the moves
// (speed, heading) whose end point speed * (sin h, cos h) lands in the obstacle's unit cell, here
// the cell facing the agent at distance `near` along `bearing` (in the cell's frame: along the
// bearing in [near, near + 1], across it in [-0.5, 0.5]). No box or polygon is this set; the
// paper's box (sector()) holds it.
ForbiddenSet cell(const Obstacle& o) {
  const std::string u = "(heading - " + number(o.bearing) + ") * _pi / 180";
  return {nullptr, std::nullopt,
          "abs(speed * cos(" + u + ") - " + number(o.near + 0.5) + ") <= 0.5 && abs(speed * sin(" +
              u + ")) <= 0.5"};
}

enum class Kind { box, polygon, nonlinear, polygonised, polygonised_coarse };

const char* to_string(Kind k) {
  switch (k) {
    case Kind::box:
      return "box";
    case Kind::polygon:
      return "polygon";
    case Kind::nonlinear:
      return "nonlinear";
    case Kind::polygonised:
      return "polygonised";
    case Kind::polygonised_coarse:
      return "polygonised-coarse";
  }
  return "?";
}

std::shared_ptr<PredicateRestriction> predicate(const std::string& text,
                                                PredicateRestriction::Mode mode) {
  return PredicateRestriction::from_expression(paper_domain(), text, mode);
}

// polygonise draws what a predicate admits: the keep form of the forbidden set gives the set.
std::vector<PolygonRestriction::Shape> polygonise(const std::string& text,
                                                  double tolerance = kTolerance) {
  const auto keep = predicate(text, PredicateRestriction::Mode::keep);
  std::vector<PolygonRestriction::Shape> shapes;
  for (iv::nlopt::Polygon& p : iv::nlopt::polygonise(*keep, 0, 1, domain_box(), tolerance))
    shapes.push_back({std::move(p.outer), std::move(p.holes)});
  return shapes;
}

std::size_t vertices(const std::vector<PolygonRestriction::Shape>& shapes) {
  std::size_t n = 0;
  for (const PolygonRestriction::Shape& s : shapes) {
    n += s.outer.size();
    for (const Ring& h : s.holes)
      n += h.size();
  }
  return n;
}

bool has(const ForbiddenSet& set, Kind kind) {
  return kind == Kind::box       ? set.box != nullptr
         : kind == Kind::polygon ? set.polygon.has_value()
                                 : true;
}

// The set forbidden as the given kind; nullptr when it has no such form.
iv::RestrictionPtr forbid(const ForbiddenSet& set, Kind kind) {
  switch (kind) {
    case Kind::box:
      return set.box;
    case Kind::polygon:
      if (!set.polygon) return nullptr;
      return std::make_shared<PolygonRestriction>(paper_domain(), kOver, *set.polygon,
                                                  std::vector<Ring>{},
                                                  PolygonRestriction::Mode::forbid);
    case Kind::nonlinear:
      return predicate(set.predicate, PredicateRestriction::Mode::forbid);
    case Kind::polygonised:
      return std::make_shared<PolygonRestriction>(paper_domain(), kOver, polygonise(set.predicate),
                                                  PolygonRestriction::Mode::forbid);
    case Kind::polygonised_coarse:
      return std::make_shared<PolygonRestriction>(paper_domain(), kOver,
                                                  polygonise(set.predicate, kCoarseTolerance),
                                                  PolygonRestriction::Mode::forbid);
  }
  return nullptr;
}

// ---- The sets of apply/... and build/... -------------------------------------------------------

// The hexagon of polygon_benchmark.cpp: [1, 2] x [30, 60] with two triangles of height 0.5.
const Ring kHexagon{{1, 30}, {2, 30}, {2.5, 45}, {2, 60}, {1, 60}, {0.5, 45}};

// An obstacle straight ahead (bearing 0: its sector crosses the heading's seam) at distance 1.
Obstacle ahead() {
  Obstacle o;
  o.bearing = 0;
  o.near = 1;
  o.half = std::atan2(0.5, o.near) * 180 / std::numbers::pi + iv::bench::kSectorMargin;
  return o;
}

struct NamedSet {
  const char* name;
  ForbiddenSet set;
};

std::vector<NamedSet> single_sets() {
  ForbiddenSet box{
      iv::BoxRestriction::from_bounds(paper_domain(), {{"speed", {1, 2}}, {"heading", {30, 60}}},
                                      iv::BoxRestriction::Mode::forbid),
      Ring{{1, 30}, {2, 30}, {2, 60}, {1, 60}},
      "speed >= 1 && speed <= 2 && heading >= 30 && heading <= 60"};
  ForbiddenSet hexagon{nullptr, kHexagon,
                       "abs(heading - 45) <= 15 && abs(speed - 1.5) <= 1 - abs(heading - 45) / 30"};
  // The exact cell, with the paper's box around it as its (outer) box form.
  ForbiddenSet obstacle = cell(ahead());
  obstacle.box = iv::bench::sector_box(ahead());
  return {{"box", box}, {"hexagon", hexagon}, {"cell", obstacle}};
}

iv::RegionPtr whole_domain() {
  return std::make_shared<iv::BoxRegion>(paper_domain(), domain_box());
}

// ---- One restriction applied to one alternative (the whole domain) ---------------------------

// r is built before the timing.
void bm_apply(benchmark::State& state, const iv::RestrictionPtr& r, bool hulls) {
  const iv::RegionPtr a = whole_domain();
  state.counters["pieces"] = static_cast<double>(r->apply(a)->pieces().size());
  const AllocationCount allocations;
  for (auto _ : state) {
    iv::RegionPtr out = r->apply(a);
    if (hulls)
      for (const iv::RegionPtr& p : out->pieces()) {
        iv::Box h = p->hull();
        benchmark::DoNotOptimize(h);
      }
    benchmark::DoNotOptimize(out);
  }
  allocations.report(state);
}

// ---- Building each restriction (once per restriction in a real program) ----------------------

void bm_build_box(benchmark::State& state) {
  for (auto _ : state) {
    auto r =
        iv::BoxRestriction::from_bounds(paper_domain(), {{"speed", {1, 2}}, {"heading", {30, 60}}},
                                        iv::BoxRestriction::Mode::forbid);
    benchmark::DoNotOptimize(r);
  }
}

void bm_build_polygon(benchmark::State& state, const Ring& ring) {
  for (auto _ : state) {
    auto r = std::make_shared<PolygonRestriction>(paper_domain(), kOver, ring, std::vector<Ring>{},
                                                  PolygonRestriction::Mode::forbid);
    benchmark::DoNotOptimize(r);
  }
}

void bm_build_expression(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    auto r = predicate(text, PredicateRestriction::Mode::forbid);
    benchmark::DoNotOptimize(r);
  }
}

// polygonise alone (the expression compiled outside the loop).
void bm_build_polygonise(benchmark::State& state, const std::string& text) {
  const auto keep = predicate(text, PredicateRestriction::Mode::keep);
  std::size_t n = 0;
  for (auto _ : state) {
    auto polygons = iv::nlopt::polygonise(*keep, 0, 1, domain_box(), kTolerance);
    n = polygons.size();
    benchmark::DoNotOptimize(polygons);
  }
  state.counters["polygons"] = static_cast<double>(n);
}

// The polygon set from polygonise's output.
void bm_build_polygon_set(benchmark::State& state, const std::string& text) {
  const std::vector<PolygonRestriction::Shape> shapes = polygonise(text);
  state.counters["vertices"] = static_cast<double>(vertices(shapes));
  for (auto _ : state) {
    auto r = std::make_shared<PolygonRestriction>(paper_domain(), kOver, shapes,
                                                  PolygonRestriction::Mode::forbid);
    benchmark::DoNotOptimize(r);
  }
}

// ---- A paper-sized decision --------------------------------------------------------------------

// The situations of paper_situation.hpp (those of intervote_bench), each AvoidObstacle
// forbidding its obstacle's `set` as `kind`. Built once, outside the timing.
std::vector<Situation> situations(ForbiddenSet (*set)(const Obstacle&), Kind kind,
                                  std::size_t& vertex_count) {
  vertex_count = 0;
  return iv::bench::make_situations(false, [&](const Obstacle& o) -> iv::RestrictionPtr {
    const ForbiddenSet s = set(o);
    if (kind == Kind::polygonised) vertex_count += vertices(polygonise(s.predicate));
    if (kind == Kind::polygonised_coarse)
      vertex_count += vertices(polygonise(s.predicate, kCoarseTolerance));
    return forbid(s, kind);
  });
}

void bm_decide(benchmark::State& state, const std::string& preset,
               ForbiddenSet (*set)(const Obstacle&), Kind kind) {
  std::size_t vertex_count = 0;
  const std::vector<Situation> sits = situations(set, kind, vertex_count);
  const iv::ActionSelector selector(paper_domain(), iv::preset(preset));
  iv::bench::report_agenda(state, selector, sits);
  double undecided = 0;
  for (const Situation& s : sits)
    undecided += static_cast<double>(selector.decide(s.behaviors, s.current).undecided);
  state.counters["undecided"] = undecided / static_cast<double>(sits.size());
  if (vertex_count > 0)
    state.counters["vertices"] = static_cast<double>(vertex_count) /
                                 static_cast<double>(sits.size() * iv::bench::kObstacles);
  const AllocationCount allocations;
  iv::bench::time_decisions(state, selector, sits);
  allocations.report(state);
}

// Registered in microseconds, the unit of docs/benchmarks.md.
template <class F>
void add(const std::string& name, F f) {
  benchmark::RegisterBenchmark(name.c_str(), std::move(f))->Unit(benchmark::kMicrosecond);
}

[[maybe_unused]] const bool kRegistered = [] {
  constexpr Kind kKinds[] = {Kind::box, Kind::polygon, Kind::nonlinear, Kind::polygonised,
                             Kind::polygonised_coarse};
  // Build costs.
  add("build/box/box", [](benchmark::State& st) { bm_build_box(st); });
  for (const NamedSet& s : single_sets()) {
    const std::string name = s.name;
    if (s.set.polygon) {
      const Ring ring = *s.set.polygon;
      add("build/" + name + "/polygon",
          [ring](benchmark::State& st) { bm_build_polygon(st, ring); });
    }
    const std::string text = s.set.predicate;
    add("build/" + name + "/compile",
        [text](benchmark::State& st) { bm_build_expression(st, text); });
    add("build/" + name + "/polygonise",
        [text](benchmark::State& st) { bm_build_polygonise(st, text); });
    add("build/" + name + "/polygon-set",
        [text](benchmark::State& st) { bm_build_polygon_set(st, text); });
  }
  // One restriction on one alternative.
  for (bool hulls : {false, true})
    for (const NamedSet& s : single_sets())
      for (Kind kind : kKinds) {
        if (!has(s.set, kind)) continue;
        const ForbiddenSet set = s.set;
        add((hulls ? "apply+hull/" : "apply/") + std::string(s.name) + "/" + to_string(kind),
            [set, kind, hulls](benchmark::State& st) { bm_apply(st, forbid(set, kind), hulls); });
      }
  // Decisions: the paper's box in each form, and the exact cell where it has a form.
  for (const char* preset : {"median-after", "median-before", "one-of-result"})
    for (Kind kind : kKinds) {
      const std::string p = preset;
      if (kind == Kind::polygonised_coarse && p != "median-after") continue;
      add("decide/" + p + "/sector/" + to_string(kind),
          [p, kind](benchmark::State& st) { bm_decide(st, p, sector, kind); });
      if (kind != Kind::box && kind != Kind::polygon)
        add("decide/" + p + "/cell/" + to_string(kind),
            [p, kind](benchmark::State& st) { bm_decide(st, p, cell, kind); });
    }
  return true;
}();

}  // namespace
