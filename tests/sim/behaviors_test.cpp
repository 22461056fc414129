// The behaviours of §4.1 and the methods of Table 2: what each behaviour proposes under each
// method, the obstacle's sector and the box restriction.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "intervote/arbiter/arbiter.hpp"
#include "intervote/error.hpp"
#include "intervote/pipeline/propose.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "intervote/sim/behaviors.hpp"
#include "intervote/sim/config.hpp"
#include "intervote/sim/method.hpp"

namespace {

using intervote::AlternativeForm;
using intervote::Behavior;
using intervote::Box;
using intervote::Domain;
using intervote::Indifference;
using intervote::Interval;
using intervote::sim::AgentState;
using intervote::sim::Cell;
using intervote::sim::Method;
using intervote::sim::method_by_name;
using intervote::sim::SimConfig;
using intervote::sim::view_obstacle;

TEST(sim_behaviors, ObstacleSectorFromTheCorners) {
  // From the centre of (0, 0), the cell east of it: corners at bearings 45, 71.57, 108.43, 135.
  const auto v = view_obstacle({0.5, 0.5}, {1, 0});
  EXPECT_DOUBLE_EQ(v.near, 0.5);
  EXPECT_DOUBLE_EQ(v.far, std::hypot(1.5, 0.5));
  EXPECT_NEAR(v.sector_lo, 45, 1e-12);
  EXPECT_NEAR(v.sector_hi, 135, 1e-12);
  // North of it, through the seam: [315, 405].
  const auto n = view_obstacle({0.5, 0.5}, {0, 1});
  EXPECT_NEAR(n.sector_lo, 315, 1e-12);
  EXPECT_NEAR(n.sector_hi, 405, 1e-12);
  // A diagonal neighbour two cells away: corners (2, 2) at 45 and (3, 2), (2, 3) either side.
  const auto d = view_obstacle({0.5, 0.5}, {2, 2});
  EXPECT_DOUBLE_EQ(d.near, std::hypot(1.5, 1.5));
  const double half = 45 - std::atan2(1.5, 2.5) * 180 / std::numbers::pi;
  EXPECT_NEAR(d.sector_lo, 45 - half, 1e-12);
  EXPECT_NEAR(d.sector_hi, 45 + half, 1e-12);
}

TEST(sim_behaviors, SectorAndNearDistanceHoldEveryMoveIntoTheCell) {
  // Direct geometry: any point of the cell is at least `near` away, in a bearing of the sector.
  intervote::Rng rng(3);
  for (int trial = 0; trial < 2000; ++trial) {
    const intervote::sim::Vec2 p{rng.uniform(0, 1), rng.uniform(0, 1)};
    const Cell c{static_cast<int>(rng.index(5)) - 2, static_cast<int>(rng.index(5)) - 2};
    if (c == (Cell{0, 0})) continue;
    const auto v = view_obstacle(p, c);
    const intervote::sim::Vec2 e{c.x + rng.uniform(0, 1), c.y + rng.uniform(0, 1)};
    const double s = intervote::sim::distance(p, e), h = intervote::sim::bearing(p, e);
    EXPECT_GE(s, v.near - 1e-12);
    EXPECT_LE(s, v.far + 1e-12);
    double rel = std::fmod(h - v.sector_lo + 720, 360.0);
    if (rel > 359.999999) rel -= 360;
    EXPECT_LE(rel, v.sector_hi - v.sector_lo + 1e-9) << "bearing " << h;
    EXPECT_GE(rel, -1e-9);
  }
}

TEST(sim_behaviors, BoxRestrictionForbidsTheSectorFromTheNearDistance) {
  const auto domain = std::make_shared<const Domain>(intervote::sim::action_domain(SimConfig{}));
  const auto r = intervote::sim::avoid_box_restriction(domain, view_obstacle({0.5, 0.5}, {1, 0}));
  ASSERT_TRUE(r);
  const auto* box = dynamic_cast<const intervote::BoxRestriction*>(r.get());
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->mode(), intervote::BoxRestriction::Mode::forbid);
  EXPECT_DOUBLE_EQ(box->box()[0].lo, 0.5);
  EXPECT_DOUBLE_EQ(box->box()[0].hi, 3);
  EXPECT_NEAR(box->box()[1].lo, 45, 1e-12);
  EXPECT_NEAR(box->box()[1].hi, 135, 1e-12);
  EXPECT_FALSE(r->admits({1, 90}));
  EXPECT_FALSE(r->admits({3, 100}));  // passing over the cell is forbidden too
  EXPECT_TRUE(r->admits({0.4, 90}));
  EXPECT_TRUE(r->admits({1, 30}));
  // Out of reach: nothing to forbid.
  EXPECT_FALSE(intervote::sim::avoid_box_restriction(domain, view_obstacle({0.5, 0.5}, {5, 0})));
}

// One step's behaviours under a method: the agent at (0.5, 0.5), speed 1, heading 45, the
// target at (20, 20) (bearing 45), one obstacle east of it (sector [45, 135], near 0.5).
std::vector<Behavior> step_behaviors(const Method& m, const SimConfig& config = {}) {
  const auto domain = std::make_shared<const Domain>(intervote::sim::action_domain(config));
  const AgentState agent{{0.5, 0.5}, 1, 45};
  const std::vector<Cell> perceived{{1, 0}};
  return intervote::sim::make_behaviors(config, m, domain, agent, {20, 20}, perceived);
}

void expect_box(const Box& b, Interval speed, Interval heading) {
  ASSERT_EQ(b.size(), 2u);
  EXPECT_NEAR(b[0].lo, speed.lo, 1e-12);
  EXPECT_NEAR(b[0].hi, speed.hi, 1e-12);
  EXPECT_NEAR(b[1].lo, heading.lo, 1e-9);
  EXPECT_NEAR(b[1].hi, heading.hi, 1e-9);
}

TEST(sim_behaviors, IntervalMethodsProposeIntervals) {
  for (const char* name :
       {"median-before", "median-after", "one-of-result", "exact-median-after"}) {
    SCOPED_TRACE(name);
    if (!intervote::sim::available(method_by_name(name))) continue;  // a build without NLopt
    const auto bs = step_behaviors(method_by_name(name));
    ASSERT_EQ(bs.size(), 4u);
    EXPECT_EQ(bs[0].name, "GoFast");
    EXPECT_EQ(bs[1].name, "TowardGoal");
    EXPECT_EQ(bs[2].name, "Inertia");
    EXPECT_EQ(bs[3].name, "AvoidObstacle(1,0)");
    for (const Behavior& b : bs)
      ASSERT_EQ(b.proposals.size(), 1u);
    // GoFast: the wished speed, indifferent to the heading (the whole circle).
    expect_box(bs[0].proposals[0].box, {1, 1}, {0, 360});
    EXPECT_FALSE(bs[0].proposals[0].indifferent[0]);
    EXPECT_TRUE(bs[0].proposals[0].indifferent[1]);
    // TowardGoal: bearing 45 ± 10 at the current speed; Inertia: speed 1, heading 45 ± 5.
    expect_box(bs[1].proposals[0].box, {1, 1}, {35, 55});
    expect_box(bs[2].proposals[0].box, {1, 1}, {40, 50});
    // AvoidObstacle: at most the current speed, the clear arc 140 -> 40 through the seam.
    expect_box(bs[3].proposals[0].box, {0, 1}, {140, 40});
    EXPECT_FALSE(bs[3].proposals[0].indifferent[1]);
    for (std::size_t b = 0; b < 3; ++b)
      EXPECT_TRUE(bs[b].restrictions.empty());
    ASSERT_EQ(bs[3].restrictions.size(), 1u);
    EXPECT_EQ(bs[3].restrictions[0]->kind(),
              std::string_view(name).starts_with("exact-") ? "nonlinear" : "box");
  }
}

TEST(sim_behaviors, DiscreteMethodsProposeValues) {
  for (const char* name : {"no-indiff-1", "product"}) {
    SCOPED_TRACE(name);
    const auto bs = step_behaviors(method_by_name(name));
    ASSERT_EQ(bs.size(), 4u);
    expect_box(bs[0].proposals[0].box, {1, 1}, {0, 360});
    EXPECT_TRUE(bs[0].proposals[0].indifferent[1]);  // the method decides what indifference is
    expect_box(bs[1].proposals[0].box, {1, 1}, {45, 45});
    expect_box(bs[2].proposals[0].box, {1, 1}, {45, 45});
    // One bound of the obstacle's sector, 5 degrees clear: 40 is nearer heading 45 than 140.
    ASSERT_EQ(bs[3].proposals.size(), 1u);
    expect_box(bs[3].proposals[0].box, {1, 1}, {40, 40});
  }
  const auto two = step_behaviors(method_by_name("no-indiff-2"));
  ASSERT_EQ(two[3].proposals.size(), 2u);  // one alternative for each bound of the obstacle
  expect_box(two[3].proposals[0].box, {1, 1}, {40, 40});
  expect_box(two[3].proposals[1].box, {1, 1}, {140, 140});
}

TEST(sim_behaviors, TheCoreCompletesIndifferenceAsTheMethodSays) {
  const Domain d = intervote::sim::action_domain(SimConfig{});
  const intervote::Point current{1, 45};
  // no-indiff-1: GoFast's heading becomes the current one.
  {
    const Method m = method_by_name("no-indiff-1");
    const auto p = intervote::propose(d, step_behaviors(m), m.options.alternatives,
                                      m.options.indifference, current);
    ASSERT_EQ(p.candidates.size(), 4u);
    expect_box(p.candidates[0].box, {1, 1}, {45, 45});
  }
  // product: GoFast's Joker heading takes every heading the others give: 40 and 45.
  {
    const Method m = method_by_name("product");
    const auto p = intervote::propose(d, step_behaviors(m), m.options.alternatives,
                                      m.options.indifference, current);
    ASSERT_EQ(p.candidates.size(), 5u);
    expect_box(p.candidates[0].box, {1, 1}, {40, 40});
    expect_box(p.candidates[1].box, {1, 1}, {45, 45});
    EXPECT_EQ(p.candidates[1].behavior, 0u);
  }
  // Intervals: the whole circle, left out of GoFast's measure.
  {
    const Method m = method_by_name("one-of-result");
    const auto p = intervote::propose(d, step_behaviors(m), m.options.alternatives,
                                      m.options.indifference, current);
    ASSERT_EQ(p.candidates.size(), 4u);
    expect_box(p.candidates[0].box, {1, 1}, {0, 360});
    EXPECT_TRUE(p.preferred[0][0].indifferent[1]);
  }
}

TEST(sim_behaviors, ToleranceAndMarginAreParameters) {
  SimConfig c;
  c.goal_tolerance = 0;
  c.inertia_heading_tolerance = 0;
  c.inertia_speed_tolerance = 0.25;
  c.avoid_margin = 20;
  const auto bs = step_behaviors(method_by_name("median-after"), c);
  expect_box(bs[1].proposals[0].box, {1, 1}, {45, 45});
  expect_box(bs[2].proposals[0].box, {0.75, 1.25}, {45, 45});
  expect_box(bs[3].proposals[0].box, {0, 1}, {155, 25});
  const auto two = step_behaviors(method_by_name("no-indiff-2"), c);
  expect_box(two[3].proposals[0].box, {1, 1}, {25, 25});
  expect_box(two[3].proposals[1].box, {1, 1}, {155, 155});
}

TEST(sim_behaviors, AvoidObstacleSpeedCap) {
  // Stopped (speed 0): by default AvoidObstacle accepts up to the wished speed; read literally
  // (the current speed) only 0.
  const SimConfig c;
  const auto domain = std::make_shared<const Domain>(intervote::sim::action_domain(c));
  const AgentState stopped{{0.5, 0.5}, 0, 45};
  const std::vector<Cell> perceived{{1, 0}};
  auto avoid = [&](const SimConfig& config, const char* method) {
    return intervote::sim::make_behaviors(config, method_by_name(method), domain, stopped, {20, 20},
                                          perceived)[3]
        .proposals[0]
        .box;
  };
  expect_box(avoid(c, "median-after"), {0, 1}, {140, 40});
  expect_box(avoid(c, "no-indiff-1"), {1, 1}, {40, 40});
  SimConfig literal;
  literal.avoid_speed = intervote::sim::AvoidSpeed::current;
  expect_box(avoid(literal, "median-after"), {0, 0}, {140, 40});
  expect_box(avoid(literal, "no-indiff-1"), {0, 0}, {40, 40});
  // Faster than wished: the current speed either way.
  const AgentState fast{{0.5, 0.5}, 2, 45};
  EXPECT_EQ(intervote::sim::make_behaviors(c, method_by_name("median-after"), domain, fast,
                                           {20, 20}, perceived)[3]
                .proposals[0]
                .box[0],
            (Interval{0, 2}));
}

TEST(sim_behaviors, MethodsAreThePresetsOfTable2) {
  using intervote::BeforeVote;
  const Method n1 = method_by_name("no-indiff-1"), n2 = method_by_name("no-indiff-2"),
               pr = method_by_name("product"), mb = method_by_name("median-before"),
               ma = method_by_name("median-after"), oo = method_by_name("one-of-result");
  EXPECT_EQ(n1.options.alternatives, AlternativeForm::discrete);
  EXPECT_EQ(n1.options.indifference, Indifference::current);
  EXPECT_EQ(n1.avoid, intervote::sim::AvoidProposals::one);
  EXPECT_EQ(n2.options.indifference, Indifference::current);
  EXPECT_EQ(n2.avoid, intervote::sim::AvoidProposals::bounds);
  EXPECT_EQ(pr.options.alternatives, AlternativeForm::discrete);
  EXPECT_EQ(pr.options.indifference, Indifference::joker);
  EXPECT_EQ(mb.options.alternatives, AlternativeForm::intervals);
  EXPECT_EQ(mb.options.indifference, Indifference::domain);
  EXPECT_EQ(mb.options.before, BeforeVote::median);
  EXPECT_EQ(ma.options.before, BeforeVote::none);
  EXPECT_EQ(ma.options.select.method->name(), "median");
  EXPECT_EQ(oo.options.select.method->name(), "normal-current");
  for (const Method* m : {&n1, &n2, &pr, &mb, &ma, &oo}) {
    EXPECT_EQ(m->restriction, intervote::sim::RestrictionForm::box);
    EXPECT_EQ(m->options.preference.measure, intervote::Measure::dissemblance);
    EXPECT_EQ(m->options.vote.rule->name(), "inverse-borda");
  }
  for (const char* base : {"median-before", "median-after", "one-of-result"}) {
    const Method e = method_by_name(std::string("exact-") + base);
    EXPECT_EQ(e.name, std::string("exact-") + base);
    EXPECT_EQ(e.restriction, intervote::sim::RestrictionForm::exact);
    EXPECT_EQ(to_json(e).at("select"), to_json(method_by_name(base)).at("select"));
    EXPECT_EQ(to_json(e).at("before"), to_json(method_by_name(base)).at("before"));
    const Method p = method_by_name(std::string("polygon-") + base);
    EXPECT_EQ(p.restriction, intervote::sim::RestrictionForm::polygon);
    EXPECT_EQ(to_json(p).at("restriction"), "polygon");
    EXPECT_EQ(to_json(p).at("select"), to_json(method_by_name(base)).at("select"));
  }
  // The non-voting baselines: median-after's interval proposals, decided by an arbiter.
  for (const char* base : {"priority", "fusion", "context-steering", "damn"}) {
    const Method b = method_by_name(base);
    ASSERT_NE(b.options.baseline, nullptr);
    EXPECT_EQ(b.options.baseline->name(), base);
    EXPECT_EQ(b.options.alternatives, intervote::AlternativeForm::intervals);
    EXPECT_EQ(to_json(b).at("baseline"), base);  // at the simulator's defaults: by name
  }
  // priority ranks the simulator's behaviours: avoidance over goal over inertia over speed.
  EXPECT_EQ(method_by_name("priority").options.baseline->parameters(),
            (intervote::Parameters{{"order", intervote::sim::priority_order()}}));
  EXPECT_EQ(intervote::sim::priority_order(),
            (std::vector<std::string>{"AvoidObstacle", "TowardGoal", "Inertia", "GoFast"}));
  EXPECT_EQ(intervote::sim::builtin_method_names().size(), 16u);
  EXPECT_EQ(intervote::sim::paper_method_names().size(), 6u);
  try {
    method_by_name("median-middle");
    FAIL();
  } catch (const intervote::InputError& e) {
    EXPECT_EQ(e.field(), "method");
    EXPECT_NE(std::string(e.what()).find("median-middle"), std::string::npos);
  }
}

}  // namespace
