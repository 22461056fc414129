// A polygon region in plain numbers (Region::shape): a kept polygon with a hole is one polygon
// with one hole, the vertices the scenario gave, oriented as documented, its area the region's.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "intervote/cgal/scenario.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"

namespace {

using namespace intervote;

double signed_area(const RegionShape::Ring& r) {  // the shoelace formula
  double a = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const auto& p = r[k];
    const auto& q = r[(k + 1) % r.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a / 2;
}

std::set<std::array<double, 2>> vertices(const RegionShape::Ring& r) {
  return {r.begin(), r.end()};
}

TEST(PolygonShape, AKeptPolygonWithAHoleIsItsRingsAndArea) {
  Registry registry = core_registry();
  cgal::register_kinds(registry);
  const Scenario s = ScenarioReader(std::move(registry)).parse(R"({
    "domain": [{"name": "x", "min": 0, "max": 10}, {"name": "y", "min": 0, "max": 10}],
    "behaviors": [{"name": "All", "propose": {},
      "restrict": [{"keep": {"polygon": {"over": ["x", "y"],
                    "points": [[1, 1], [9, 1], [9, 9], [1, 9]],
                    "holes": [[[4, 4], [4, 6], [6, 6], [6, 4]]]}}}]}]})");
  const Decision d = ActionSelector(s.domain, s.options).decide(s.behaviors, s.current);
  ASSERT_EQ(d.agenda.size(), 1u);  // a hole does not disconnect
  const RegionShape shape = d.agenda[0].region->shape();
  EXPECT_EQ(shape.kind, "polygon");
  EXPECT_TRUE(shape.exact);
  EXPECT_EQ(shape.plane, (std::array<std::size_t, 2>{0, 1}));
  ASSERT_EQ(shape.polygons.size(), 1u);
  const RegionShape::Polygon& p = shape.polygons[0];
  EXPECT_EQ(vertices(p.outer), (std::set<std::array<double, 2>>{{1, 1}, {9, 1}, {9, 9}, {1, 9}}));
  ASSERT_EQ(p.holes.size(), 1u);
  EXPECT_EQ(vertices(p.holes[0]),
            (std::set<std::array<double, 2>>{{4, 4}, {4, 6}, {6, 6}, {6, 4}}));
  EXPECT_DOUBLE_EQ(signed_area(p.outer), 64);     // counter-clockwise
  EXPECT_DOUBLE_EQ(signed_area(p.holes[0]), -4);  // clockwise
  EXPECT_DOUBLE_EQ(d.agenda[0].region->measure(), 60);
  EXPECT_TRUE(shape.segments.empty());
}

}  // namespace
