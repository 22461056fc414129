// Every selected action satisfies every restriction (docs/design.md §3.7): random decisions mixing
// box, nonlinear and (when CGAL is built) polygon restrictions, through every point selector.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "intervote/io/registry.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "nlopt_support.hpp"
#ifdef INTERVOTE_TEST_CGAL
#include "intervote/cgal/polygon_restriction.hpp"
#endif

namespace {

using namespace intervote;
using nlopt::PredicateRestriction;

std::string number(double x) {
  return std::to_string(x);  // six decimals: plenty for a random constant
}

// One random restriction of any kind the build has, keep or forbid.
RestrictionPtr random_restriction(const std::shared_ptr<const Domain>& d, Rng& rng, int& kinds) {
  (void)kinds;  // counts polygons, when the build has them
  const bool keep = rng.uniform() < 0.3;
  const std::size_t kind = rng.index(3);
  if (kind == 0) {
    const double s = rng.uniform(0, 15), h = rng.uniform(0, 360);
    return BoxRestriction::from_bounds(
        d, {{"speed", {s, s + rng.uniform(2, 10)}}, {"heading", {h, std::fmod(h + 90, 360)}}},
        keep ? BoxRestriction::Mode::keep : BoxRestriction::Mode::forbid);
  }
#ifdef INTERVOTE_TEST_CGAL
  if (kind == 2) {
    ++kinds;
    const double s = rng.uniform(0, 15), h = rng.uniform(-30, 330);
    const cgal::PolygonRestriction::Ring tri{{s, h},
                                             {s + rng.uniform(3, 10), h + rng.uniform(-20, 20)},
                                             {s + 2, h + rng.uniform(40, 120)}};
    return std::make_shared<cgal::PolygonRestriction>(
        d, std::array<std::string, 2>{"speed", "heading"}, tri,
        std::vector<cgal::PolygonRestriction::Ring>{},
        keep ? cgal::PolygonRestriction::Mode::keep : cgal::PolygonRestriction::Mode::forbid);
  }
#endif
  const auto mode = keep ? PredicateRestriction::Mode::keep : PredicateRestriction::Mode::forbid;
  if (rng.uniform() < 0.5)
    return PredicateRestriction::from_expression(
        d, "speed * tan(heading * _pi / 180) < " + number(rng.uniform(-10, 10)), mode);
  return PredicateRestriction::from_expression(
      d,
      "(speed - " + number(rng.uniform(0, 20)) + ")^2 + ((heading - " +
          number(rng.uniform(0, 360)) + ") / 18)^2 < " + number(rng.uniform(4, 40)),
      mode);
}

TEST(SelectionProperty, EveryActionSatisfiesEveryRestriction) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 20, false}, {"heading", 0, 360, true}});
  const char* methods[] = {"median",   "uniform",   "normal-current", "closest-current",
                           "proposer", "chebyshev", "consensus"};
  Rng rng(77);
  int actions = 0, polygons = 0, locked = 0;
  for (int trial = 0; trial < 70; ++trial) {
    std::vector<Behavior> behaviors;
    std::vector<RestrictionPtr> all;
    for (std::size_t b = 0, n = 2 + rng.index(3); b < n; ++b) {
      const double s = rng.uniform(0, 18), h = rng.uniform(0, 360);
      Behavior beh{"b" + std::to_string(b),
                   {Alternative::from_bounds(
                       *d, {{"speed", {s, std::min(20.0, s + rng.uniform(0, 6))}},
                            {"heading", {h, std::fmod(h + rng.uniform(0, 120), 360)}}})},
                   {}};
      if (rng.uniform() < 0.7) {
        beh.restrictions.push_back(random_restriction(d, rng, polygons));
        all.push_back(beh.restrictions.back());
      }
      behaviors.push_back(std::move(beh));
    }
    const Point current{rng.uniform(0, 20), rng.uniform(0, 360)};
    for (const char* m : methods) {
      Options o;
      o.select.method = nltest::nlopt_registry().make_selector(m);
      o.vote.seed = static_cast<std::uint64_t>(trial);
      const Decision dec = ActionSelector(d, o).decide(behaviors, current);
      SCOPED_TRACE("trial " + std::to_string(trial) + " selector " + m);
      if (!dec.action) {
        // Only when there is nothing to choose from, or only undecided pieces.
        EXPECT_TRUE(!dec.winner || dec.undecided > 0)
            << dec.agenda[*dec.winner].region->kind() << " measure "
            << dec.agenda[*dec.winner].region->measure() << " hull "
            << dec.agenda[*dec.winner].hull[0].lo << " " << dec.agenda[*dec.winner].hull[0].hi
            << " x " << dec.agenda[*dec.winner].hull[1].lo << " "
            << dec.agenda[*dec.winner].hull[1].hi;
        ++locked;
        continue;
      }
      ++actions;
      EXPECT_TRUE(dec.agenda[*dec.winner].region->contains(*dec.action));
      for (const RestrictionPtr& r : all)
        EXPECT_TRUE(r->admits(*dec.action)) << r->kind();
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(actions, 250);
  std::cout << actions << " actions, " << locked << " without, " << polygons
            << " polygon restrictions\n";
}

}  // namespace
