// The "polygon" restriction kind in scenario files: a decision end to end, errors that name their
// field, and polygons mixed with box restrictions and with restrictions over another plane.

#include <gtest/gtest.h>

#include <thread>

#include "cgal_support.hpp"
#include "intervote/cgal/scenario.hpp"
#include "intervote/error.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/random.hpp"

namespace {

using namespace ivcgal;
using intervote::ActionSelector;
using intervote::InputError;
using intervote::ScenarioReader;

const char* kScenario = R"({
  "domain": [{"name": "speed", "min": 0, "max": 3},
             {"name": "heading", "min": 0, "max": 360, "circular": true}],
  "current": {"speed": 1, "heading": 45},
  "behaviors": [
    {"name": "GoFast", "propose": {"speed": [1, 3], "heading": [0, 90]}},
    {"name": "Avoid", "propose": {"speed": [0, 1]},
     "restrict": [{"forbid": {"polygon": {"over": ["speed", "heading"],
                   "points": [[1, 30], [2, 30], [2.5, 45], [2, 60], [1, 60], [0.5, 45]]}}},
                  {"keep": {"polygon": {"over": ["heading", "speed"],
                   "points": [[-30, 0], [120, 0], [120, 3], [-30, 3]],
                   "holes": [[[60, 2.8], [70, 2.8], [70, 2.9]]]}}}]}
  ]
})";

ScenarioReader reader() {
  intervote::Registry r = intervote::core_registry();
  intervote::cgal::register_kinds(r);
  return ScenarioReader(std::move(r));
}

TEST(PolygonScenario, DecidesEndToEnd) {
  const auto s = reader().parse(kScenario);
  ASSERT_EQ(s.behaviors[1].restrictions.size(), 2u);
  EXPECT_EQ(s.behaviors[1].restrictions[0]->kind(), "polygon");
  for (const char* method :
       {"median", "uniform", "closest-current", "normal-current", "proposer"}) {
    auto o = s.options;
    o.select.method = intervote::core_registry().make_selector(method);
    const ActionSelector selector(s.domain, o);
    const auto dec = selector.decide(s.behaviors, s.current);
    SCOPED_TRACE(method);
    ASSERT_EQ(dec.agenda.size(), 2u);
    // GoFast's box loses the part of the hexagon at speed >= 1 (a rectangle of 30 and a
    // triangle of 7.5) and the hole of the kept polygon (0.5); Avoid's whole heading circle is
    // cut to [330, 120] by the kept polygon (through the seam), minus the hexagon's tip (7.5).
    EXPECT_EQ(dec.agenda[0].hull, (Box{{1, 3}, {0, 90}}));
    EXPECT_EQ(dec.agenda[1].hull, (Box{{0, 1}, {330, 120}}));
    EXPECT_DOUBLE_EQ(dec.agenda[0].region->measure(), 180.0 - 30 - 7.5 - 0.5);
    EXPECT_DOUBLE_EQ(dec.agenda[1].region->measure(), 150.0 - 7.5);
    ASSERT_TRUE(dec.action);
    EXPECT_TRUE(dec.agenda[*dec.winner].region->contains(*dec.action));
    for (const auto& b : s.behaviors)
      for (const auto& r : b.restrictions)
        EXPECT_TRUE(r->admits(*dec.action));
  }
}

TEST(PolygonScenario, ErrorsNameTheirField) {
  auto field_of = [](const std::string& restriction) {
    const std::string text = R"({"domain": [{"name": "speed", "min": 0, "max": 3},
        {"name": "heading", "min": 0, "max": 360, "circular": true}],
      "behaviors": [{"name": "a"}, {"name": "b", "restrict": [)" +
                             restriction + "]}]}";
    try {
      reader().parse(text);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  const std::string f = "behaviors[1].restrict[0].forbid.polygon";
  EXPECT_EQ(field_of(R"({"forbid": {"polygon": {"over": ["speed", "heading"],
                "points": [[0, 0], [1, 0], [1]]}}})"),
            f + ".points[2]");
  EXPECT_EQ(field_of(R"({"forbid": {"polygon": {"over": ["speed", "heading"],
                "points": [[0, 0], [1, 0], [1, "x"]]}}})"),
            f + ".points[2][1]");
  EXPECT_EQ(field_of(R"({"forbid": {"polygon": {"over": ["speed", "heading"],
                "points": [[0, 0], [1, 1], [1, 0], [0, 1]]}}})"),
            f + ".points");
  EXPECT_EQ(field_of(R"({"forbid": {"polygon": {"over": ["speed", "heading"],
                "points": [[0, 0], [1, 1], [2, 2]]}}})"),
            f + ".points");
  EXPECT_EQ(field_of(R"({"forbid": {"polygon": {"over": ["speed", "heading"],
                "points": [[0, 0], [3, 0], [0, 3]], "holes": [[[0.1, 0.1], [0.2, 0.1]]]}}})"),
            f + ".holes[0]");
  EXPECT_EQ(field_of(R"({"forbid": {"polygon": {"over": ["speed", "tilt"],
                "points": [[0, 0], [3, 0], [0, 3]]}}})"),
            f + ".over[1]");
  EXPECT_EQ(field_of(R"({"forbid": {"polygon": {"over": ["speed"],
                "points": [[0, 0], [3, 0], [0, 3]]}}})"),
            f + ".over");
  EXPECT_EQ(field_of(R"({"forbid": {"polygon": {"points": [[0, 0], [3, 0], [0, 3]]}}})"),
            f + ".over");
  EXPECT_EQ(field_of(R"({"forbid": {"polygon": {"over": ["speed", "heading"]}}})"), f + ".points");
  EXPECT_EQ(field_of(R"({"forbid": {"polygon": {"over": ["speed", "heading"],
                "points": [[0, 0], [3, 0], [0, 3]], "colour": "red"}}})"),
            f + ".colour");
  EXPECT_EQ(field_of(R"({"forbid": {"polygon": [[0, 0], [3, 0], [0, 3]]}})"), f);
  EXPECT_EQ(field_of(R"({"forbid": {"polygon": {"over": ["speed", "heading"],
                "points": [[0, 0], [3, 0], [0, 3]]}}})"),
            "no error");
}

// Over three components a polygon on (speed, heading) and one on (heading, depth) have no
// common plane: both are convex parts with exact edges, so the second cuts the first's
// polytopes into polytopes over all three (exact). Every point the result gives must satisfy
// both.
TEST(PolygonScenario, PolygonsOverTwoPlanes) {
  const auto d = std::make_shared<const Domain>(std::vector<Component>{
      {"speed", 0, 3, false}, {"heading", 0, 360, true}, {"depth", 0, 10, false}});
  const auto a = std::make_shared<PolygonRestriction>(
      d, std::array<std::string, 2>{"speed", "heading"},
      Ring{{1, 30}, {2, 30}, {2.5, 45}, {2, 60}, {1, 60}, {0.5, 45}}, std::vector<Ring>{},
      PolygonRestriction::Mode::forbid);
  const auto b = std::make_shared<PolygonRestriction>(
      d, std::array<std::string, 2>{"heading", "depth"}, Ring{{-20, 0}, {20, 0}, {0, 8}},
      std::vector<Ring>{}, PolygonRestriction::Mode::keep);
  const RegionPtr start = std::make_shared<BoxRegion>(d, Box{{0, 3}, {0, 360}, {0, 10}});
  const RegionPtr one = a->apply(start);
  EXPECT_EQ(one->kind(), "polytope");
  const RegionPtr two = b->apply(one);
  ASSERT_FALSE(two->empty());
  EXPECT_EQ(two->kind(), "polytope");
  intervote::Rng rng(3);
  for (int k = 0; k < 200; ++k) {
    const auto x = two->sample(rng);
    ASSERT_TRUE(x);
    EXPECT_TRUE(a->admits(*x)) << describe(*x);
    EXPECT_TRUE(b->admits(*x)) << describe(*x);
  }
  // The hull contains the exact set: heading within [340, 20] through the seam.
  const Box h = two->hull();
  EXPECT_TRUE(intervote::contains(*d, h, {1, 0, 1}));
}

// Restrictions and regions are shared by concurrent decisions: the same answers on 4 threads.
TEST(PolygonScenario, ConcurrentDecisions) {
  const auto s = reader().parse(kScenario);
  auto o = s.options;
  o.select.method = intervote::core_registry().make_selector("uniform");
  const ActionSelector selector(s.domain, o);
  std::vector<intervote::Decision> serial;
  for (std::uint64_t seed = 0; seed < 40; ++seed)
    serial.push_back(selector.decide(s.behaviors, s.current, seed));
  std::vector<std::vector<intervote::Decision>> parallel(6);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < parallel.size(); ++t)
    threads.emplace_back([&, t] {
      for (std::uint64_t seed = 0; seed < 40; ++seed)
        parallel[t].push_back(selector.decide(s.behaviors, s.current, seed));
    });
  for (std::thread& t : threads)
    t.join();
  for (const auto& run : parallel)
    for (std::size_t k = 0; k < serial.size(); ++k) {
      EXPECT_EQ(run[k].action, serial[k].action);
      EXPECT_EQ(run[k].scores, serial[k].scores);
    }
}

// One region, one restriction, read by several threads at once: the same results as alone.
TEST(PolygonScenario, SharedRegionAcrossThreads) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 3, false}, {"heading", 0, 360, true}});
  const auto hexagon = std::make_shared<PolygonRestriction>(
      d, std::array<std::string, 2>{"speed", "heading"},
      Ring{{1, 30}, {2, 30}, {2.5, 45}, {2, 60}, {1, 60}, {0.5, 45}}, std::vector<Ring>{},
      PolygonRestriction::Mode::forbid);
  const auto seam = std::make_shared<PolygonRestriction>(
      d, std::array<std::string, 2>{"heading", "speed"}, Ring{{-40, 0}, {40, 0}, {0, 2}},
      std::vector<Ring>{}, PolygonRestriction::Mode::forbid);
  const RegionPtr region = hexagon->apply(std::make_shared<BoxRegion>(d, Box{{0, 3}, {300, 90}}));
  struct Result {
    double measure = 0;
    std::vector<Box> hulls;
    std::vector<Point> points;
  };
  auto work = [&] {
    Result r;
    intervote::Rng rng(5);
    for (int k = 0; k < 30; ++k) {
      const RegionPtr a = seam->apply(region);
      const RegionPtr b = a->forbid({{0, 1.5}, {10, 20}})->keep({{0.5, 3}, {0, 360}});
      r.measure += b->measure();
      for (const RegionPtr& p : b->pieces())
        r.hulls.push_back(p->hull());
      r.points.push_back(*b->sample(rng));
      r.points.push_back(*b->nearest({1.5, 45}));
    }
    return r;
  };
  const Result alone = work();
  std::vector<Result> results(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < results.size(); ++t)
    threads.emplace_back([&, t] { results[t] = work(); });
  for (std::thread& t : threads)
    t.join();
  for (const Result& r : results) {
    EXPECT_EQ(r.measure, alone.measure);
    EXPECT_EQ(r.hulls, alone.hulls);
    EXPECT_EQ(r.points, alone.points);
  }
}

}  // namespace
