// The consensus selector: the point of the winning region that minimises the sum of the
// behaviours' normalised distances to their proposals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "intervote/error.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/nlopt/consensus.hpp"
#include "intervote/nlopt/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/region/median.hpp"
#include "intervote/restriction/box_restriction.hpp"

namespace {

using namespace intervote;
using nlopt::ConsensusSelector;
using nlopt::disagreement;

std::shared_ptr<const Domain> square() {
  return std::make_shared<const Domain>(
      std::vector<Component>{{"x", 0, 10, false}, {"y", 0, 10, false}});
}

Alternative at(double x, double y) {
  return {Box{{x, x}, {y, y}}, Flags(2, false)};
}

std::optional<Point> select(const Region& region, const std::vector<std::vector<Alternative>>& p) {
  const Box hull = region.hull();
  const std::optional<Point> current;
  const PreferenceOptions preference;
  const std::vector<Behavior> behaviors;
  const SelectionContext ctx{region, hull, 0, p, current, preference, behaviors};
  Rng rng(1);
  return ConsensusSelector{}.select(ctx, rng);
}

// Three behaviours at the corners (0,0), (10,0), (0,10) of the square: the sum of distances is
// least at the triangle's Fermat point, on the diagonal y = x where the derivative of
// sqrt(2) t + 2 sqrt((10 - t)^2 + t^2) vanishes: t = 5 - sqrt(25/3).
TEST(Consensus, FermatPointOfThreeProposals) {
  const auto d = square();
  const std::vector<std::vector<Alternative>> p{{at(0, 0)}, {at(10, 0)}, {at(0, 10)}};
  const BoxRegion whole(d, Box{{0, 10}, {0, 10}});
  const auto x = select(whole, p);
  ASSERT_TRUE(x.has_value());
  const double t = 5 - std::sqrt(25.0 / 3);
  EXPECT_NEAR((*x)[0], t, 1e-4);
  EXPECT_NEAR((*x)[1], t, 1e-4);
  // The value: sqrt(2) t / 10 + 2 sqrt((10 - t)^2 + t^2) / 10.
  EXPECT_NEAR(disagreement(*d, p, *x), (std::numbers::sqrt2 * t + 2 * std::hypot(10 - t, t)) / 10,
              1e-9);
}

// The same proposals with [0,5]^2 forbidden: the region is an L and the free optimum is
// removed. By symmetry the optimum is on y = 5 (or x = 5) where 2x / sqrt(x^2 + 25) =
// (10 - x) / sqrt((10 - x)^2 + 25): x = 2.3085, sum 2.0188216386 (solved by bisection on that
// equation, and by a 10^-4 grid over the L).
TEST(Consensus, HeldInsideANonConvexRegion) {
  const auto d = square();
  const std::vector<std::vector<Alternative>> p{{at(0, 0)}, {at(10, 0)}, {at(0, 10)}};
  const auto forbid =
      std::make_shared<BoxRestriction>(d, Box{{0, 5}, {0, 5}}, BoxRestriction::Mode::forbid);
  const RegionPtr l = forbid->apply(std::make_shared<BoxRegion>(d, Box{{0, 10}, {0, 10}}));
  const auto x = select(*l, p);
  ASSERT_TRUE(x.has_value());
  EXPECT_TRUE(l->contains(*x));
  EXPECT_NEAR(disagreement(*d, p, *x), 2.0188216386, 1e-7);
  EXPECT_NEAR(std::min((*x)[0], (*x)[1]), 2.3085, 1e-3);
  EXPECT_NEAR(std::max((*x)[0], (*x)[1]), 5.0, 1e-9);
}

// A proposal that is a box counts zero inside it; several proposals of one behaviour count
// by the nearest; a behaviour without proposals counts nothing.
TEST(Consensus, DisagreementByHand) {
  const auto d = square();
  const Alternative wide{Box{{2, 4}, {0, 10}}, Flags(2, false)};
  const std::vector<std::vector<Alternative>> p{{wide}, {at(10, 10), at(6, 3)}, {}};
  EXPECT_DOUBLE_EQ(disagreement(*d, p, {3, 3}), 0.3);        // 0 + 0.3
  EXPECT_DOUBLE_EQ(disagreement(*d, p, {6, 7}), 0.2 + 0.4);  // (6-4)/10 + (7-3)/10
}

// Random box regions (a proposal minus forbidden boxes) and random proposals: the selected
// point lies in the region, admits every restriction, and scores no worse than the best point
// of a 1/64 grid over the region (a brute-force bound), nor than the median's point.
TEST(Consensus, NoWorseThanAGridOverRandomRegions) {
  const auto d = square();
  Rng rng(2024);
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    auto uniform_box = [&](double min_w, double max_w) {
      Box b;
      for (int i = 0; i < 2; ++i) {
        const double w = rng.uniform(min_w, max_w);
        const double lo = rng.uniform(0, 10 - w);
        b.push_back({lo, lo + w});
      }
      return b;
    };
    RegionPtr r = std::make_shared<BoxRegion>(d, uniform_box(4, 10));
    std::vector<RestrictionPtr> rs;
    for (std::size_t k = 0, n = 1 + rng.index(3); k < n; ++k) {
      rs.push_back(
          std::make_shared<BoxRestriction>(d, uniform_box(1, 5), BoxRestriction::Mode::forbid));
      r = rs.back()->apply(r);
    }
    if (r->empty() || r->measure() == 0) continue;
    std::vector<std::vector<Alternative>> p(1 + rng.index(4));
    for (auto& own : p)
      own.push_back(at(rng.uniform(0, 10), rng.uniform(0, 10)));
    const auto x = select(*r, p);
    ASSERT_TRUE(x.has_value());
    EXPECT_TRUE(r->contains(*x)) << "trial " << trial;
    for (const RestrictionPtr& q : rs)
      EXPECT_TRUE(q->admits(*x));
    const double f = disagreement(*d, p, *x);
    double grid = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 64; ++i)
      for (int j = 0; j <= 64; ++j) {
        const Point g{10.0 * i / 64, 10.0 * j / 64};
        if (r->contains(g)) grid = std::min(grid, disagreement(*d, p, g));
      }
    EXPECT_LE(f, grid + 1e-9) << "trial " << trial;
    EXPECT_LE(f, disagreement(*d, p, *median_point(*r, r->hull())) + 1e-12);
    ++compared;
  }
  EXPECT_GT(compared, 120);
}

// Through a scenario: "consensus" is a select.method once the reader knows it, and its action
// satisfies the nonlinear restriction s * tan(h) < 10.
TEST(Consensus, FromAScenarioWithANonlinearRestriction) {
  Registry registry = core_registry();
  nlopt::register_kinds(registry);
  const Scenario s = ScenarioReader(std::move(registry)).parse(R"({
    "domain": [{"name": "speed", "min": 0, "max": 20},
               {"name": "heading", "min": 0, "max": 80}],
    "select": {"method": "consensus"},
    "vote": {"tiebreak": "first"},
    "behaviors": [
      {"name": "GoFast", "propose": [{"speed": [15, 20]}]},
      {"name": "Turn", "propose": [{"heading": [60, 80]}],
       "restrict": [{"keep": {"where": "speed * tan(heading * _pi / 180) < 10"}}]}
    ]})");
  const Decision dec = ActionSelector(s.domain, s.options).decide(s.behaviors, s.current);
  ASSERT_TRUE(dec.action.has_value());
  const Point& a = *dec.action;
  EXPECT_LE(a[0] * std::tan(a[1] * std::numbers::pi / 180), 10.0);
  EXPECT_THROW(ScenarioReader{}.parse(R"({"domain": [{"name": "x", "min": 0, "max": 1}],
    "select": {"method": "consensus"}, "behaviors": []})"),
               InputError);
}

}  // namespace
