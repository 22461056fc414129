// A polytope region in plain numbers (Region::shape): its parts' boxes and half-spaces hold
// exactly the points the region holds, on a grid off the facets (the sums here are rounded,
// the region's membership is exact).

#include <gtest/gtest.h>

#include "intervote/io/scenario.hpp"
#include "intervote/linear/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"

namespace {

using namespace intervote;

bool in_part(const RegionShape::Part& part, const Point& x) {
  for (std::size_t c = 0; c < x.size(); ++c)
    if (x[c] < part.box[c].lo || x[c] > part.box[c].hi) return false;
  for (const RegionShape::HalfSpace& h : part.facets) {
    double ax = 0;
    for (std::size_t k = 0; k < h.over.size(); ++k)
      ax += h.a[k] * x[h.over[k]];
    if (ax > h.b) return false;
  }
  return true;
}

TEST(PolytopeShape, PartsHoldTheRegionsPoints) {
  Registry registry = core_registry();
  linear::register_kinds(registry);
  // A square minus the triangle x + y >= 3: one region, cut by a coupled facet.
  const Scenario s = ScenarioReader(std::move(registry)).parse(R"({
    "domain": [{"name": "x", "min": 0, "max": 2}, {"name": "y", "min": 0, "max": 2}],
    "behaviors": [{"name": "All", "propose": {},
      "restrict": [{"forbid": {"linear": [{"a": {"x": 1, "y": 1}, "ge": 3}]}},
                   {"keep": {"linear": [{"a": {"x": 1, "y": -2}, "le": 1}]}}]}]})");
  const Decision d = ActionSelector(s.domain, s.options).decide(s.behaviors, s.current);
  ASSERT_FALSE(d.agenda.empty());
  for (const AgendaItem& item : d.agenda) {
    const RegionShape shape = item.region->shape();
    EXPECT_EQ(shape.kind, "polytope");
    ASSERT_FALSE(shape.parts.empty());
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j <= 40; ++j) {
        const Point x{(i + 0.37) / 21, (j + 0.61) / 21};
        bool any = false;
        for (const RegionShape::Part& part : shape.parts)
          any = any || in_part(part, x);
        EXPECT_EQ(any, item.region->contains(x)) << x[0] << ", " << x[1];
      }
  }
}

}  // namespace
