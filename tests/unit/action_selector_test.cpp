// ActionSelector, Algorithm 1 end to end (docs/design.md §1, §3.3): a scenario computed by hand,
// determinism, locked decisions, vetoes, the agenda cap, split policies, bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>
#include <thread>

#include "intervote/error.hpp"
#include "intervote/io/registry.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "intervote/select/point_selectors.hpp"
#include "intervote/vote/inverse_borda.hpp"
#include "test_support.hpp"

namespace {

using intervote::ActionSelector;
using intervote::Alternative;
using intervote::Behavior;
using intervote::Box;
using intervote::BoxRestriction;
using intervote::Decision;
using intervote::Domain;
using intervote::InputError;
using intervote::LimitError;
using intervote::Options;
using intervote::Point;
using intervote::SplitPolicy;
using Mode = BoxRestriction::Mode;
using Groups = std::vector<std::vector<std::size_t>>;

const auto kMotion = std::make_shared<const Domain>(
    std::vector<intervote::Component>{{"speed", 0, 3, false}, {"heading", 0, 360, true}});
const auto kSquare = std::make_shared<const Domain>(
    std::vector<intervote::Component>{{"x", 0, 10, false}, {"y", 0, 10, false}});
const auto kLine =
    std::make_shared<const Domain>(std::vector<intervote::Component>{{"x", 0, 10, false}});

Alternative alt(const std::shared_ptr<const Domain>& d,
                const std::vector<std::pair<std::string, intervote::Interval>>& bounds) {
  return Alternative::from_bounds(*d, bounds);
}

intervote::RestrictionPtr restrict_box(
    const std::shared_ptr<const Domain>& d,
    const std::vector<std::pair<std::string, intervote::Interval>>& bounds, Mode mode) {
  return BoxRestriction::from_bounds(d, bounds, mode);
}

// GoFast, Goal and Avoid#1 on speed x heading, Avoid#1 forbidding headings [40, 80] and keeping
// speeds [0, 2.5]: docs/examples/decide-basic.json, whose decision is worked out by hand below.
std::vector<Behavior> scenario() {
  return {
      {"GoFast", {alt(kMotion, {{"speed", {1, 3}}})}, {}},
      {"Goal", {alt(kMotion, {{"speed", {1, 1}}, {"heading", {20, 40}}})}, {}},
      {"Avoid#1",
       {alt(kMotion, {{"speed", {0, 1}}, {"heading", {120, 200}}})},
       {restrict_box(kMotion, {{"heading", {40, 80}}}, Mode::forbid),
        restrict_box(kMotion, {{"speed", {0, 2.5}}}, Mode::keep)}},
  };
}

Options scenario_options() {
  Options o;
  o.preference.measure = intervote::Measure::hausdorff;
  o.preference.combine = intervote::Combine::sum;
  o.vote.rule = std::make_shared<const intervote::InverseBorda>(intervote::Ties::average);
  o.vote.tiebreak = intervote::TieBreak::first;
  o.select.method = std::make_shared<const intervote::MedianSelector>();
  return o;
}

TEST(ActionSelector, ScenarioByHand) {
  const ActionSelector selector(kMotion, scenario_options());
  const Decision d = selector.decide(scenario());

  // Restriction. GoFast [1,3] x any: forbid heading [40,80] leaves heading [80,40] through the
  // seam; keep speed [0,2.5] cuts speed to [1,2.5]. Goal [1,1] x [20,40] only touches [40,80]
  // at 40 (closure keeps it). Avoid [0,1] x [120,200] is untouched.
  ASSERT_EQ(d.agenda.size(), 3u);
  EXPECT_EQ(d.agenda[0].behavior, 0u);
  EXPECT_EQ(d.agenda[0].hull, (Box{{1, 2.5}, {80, 40}}));
  EXPECT_EQ(d.agenda[0].hull[1].hi, 40);  // stored as printed
  EXPECT_DOUBLE_EQ(d.agenda[0].region->measure(), 1.5 * 320);
  EXPECT_EQ(d.agenda[1].behavior, 1u);
  EXPECT_EQ(d.agenda[1].hull, (Box{{1, 1}, {20, 40}}));
  EXPECT_EQ(d.agenda[2].behavior, 2u);
  EXPECT_EQ(d.agenda[2].hull, (Box{{0, 1}, {120, 200}}));
  for (const auto& item : d.agenda)
    EXPECT_EQ(item.piece, 0u);

  // Measures (hausdorff, sum; speed width 3, heading geodesic over 180):
  //  GoFast (speed only): item0 max(0, 0.5)/3 = 1/6; item1 max(0, 2)/3 = 2/3;
  //                       item2 max(1, 2)/3 = 2/3.
  //  Goal: item0 speed max(0,1.5)/3 = 1/2, heading [80,40] vs [20,40]: 210 is 170 away -> 170/180;
  //        item1 0; item2 speed 1/3, heading [120,200] vs [20,40]: 200 is 160 from 40 -> 160/180.
  //  Avoid: item0 speed max(1,1.5)/3 = 1/2, heading: 340 is 140 from [120,200] -> 140/180;
  //         item1 speed 1/3, heading 160/180; item2 0.
  ASSERT_EQ(d.measures.size(), 3u);
  const double tol = 1e-12;
  EXPECT_NEAR(d.measures[0][0], 1.0 / 6, tol);
  EXPECT_NEAR(d.measures[0][1], 2.0 / 3, tol);
  EXPECT_NEAR(d.measures[0][2], 2.0 / 3, tol);
  EXPECT_NEAR(d.measures[1][0], 0.5 + 170.0 / 180, tol);
  EXPECT_NEAR(d.measures[1][1], 0.0, tol);
  EXPECT_NEAR(d.measures[1][2], 1.0 / 3 + 160.0 / 180, tol);
  EXPECT_NEAR(d.measures[2][0], 0.5 + 140.0 / 180, tol);
  EXPECT_NEAR(d.measures[2][1], 1.0 / 3 + 160.0 / 180, tol);
  EXPECT_NEAR(d.measures[2][2], 0.0, tol);

  // Ballots: GoFast 0 > {1,2}; Goal 1 > 2 > 0 (1.222 < 1.444); Avoid 2 > 1 > 0 (1.222 < 1.278).
  ASSERT_EQ(d.ballots.size(), 3u);
  EXPECT_EQ(d.ballots[0].order(), (Groups{{0}, {1, 2}}));
  EXPECT_EQ(d.ballots[1].order(), (Groups{{1}, {2}, {0}}));
  EXPECT_EQ(d.ballots[2].order(), (Groups{{2}, {1}, {0}}));

  // Scores (average ties): item0 1 + 3 + 3 = 7; item1 2.5 + 1 + 2 = 5.5; item2 2.5 + 2 + 1 = 5.5.
  EXPECT_EQ(d.scores, (std::vector<double>{7, 5.5, 5.5}));
  // Tie between 1 and 2, broken by "first"; the median of [1,1] x [20,40] is (1, 30).
  ASSERT_TRUE(d.winner.has_value());
  EXPECT_EQ(*d.winner, 1u);
  ASSERT_TRUE(d.action.has_value());
  EXPECT_EQ(*d.action, (Point{1, 30}));
  EXPECT_FALSE(d.locked());

  // Neither restriction removed an alternative.
  ASSERT_EQ(d.vetoes.size(), 2u);
  EXPECT_EQ(d.vetoes[0].behavior, 2u);
  EXPECT_EQ(d.vetoes[0].restriction, 0u);
  EXPECT_EQ(d.vetoes[0].removed, 0u);
  EXPECT_EQ(d.vetoes[1].restriction, 1u);
  EXPECT_EQ(d.vetoes[1].removed, 0u);
}

TEST(ActionSelector, ScenarioWithMinTies) {
  // min ties: GoFast gives 1, 2, 2; scores 1+3+3 = 7, 2+1+2 = 5, 2+2+1 = 5.
  Options o = scenario_options();
  o.vote.rule = std::make_shared<const intervote::InverseBorda>(intervote::Ties::min);
  EXPECT_EQ(ActionSelector(kMotion, o).decide(scenario()).scores, (std::vector<double>{7, 5, 5}));
  // dense: the same here (no position is skipped after the tie ends the ballot).
  o.vote.rule = std::make_shared<const intervote::InverseBorda>(intervote::Ties::dense);
  EXPECT_EQ(ActionSelector(kMotion, o).decide(scenario()).scores, (std::vector<double>{7, 5, 5}));
}

void expect_same(const Decision& a, const Decision& b) {
  ASSERT_EQ(a.agenda.size(), b.agenda.size());
  for (std::size_t i = 0; i < a.agenda.size(); ++i) {
    EXPECT_EQ(a.agenda[i].behavior, b.agenda[i].behavior);
    EXPECT_EQ(a.agenda[i].proposal, b.agenda[i].proposal);
    EXPECT_EQ(a.agenda[i].piece, b.agenda[i].piece);
    EXPECT_EQ(a.agenda[i].hull, b.agenda[i].hull);
  }
  ASSERT_EQ(a.ballots.size(), b.ballots.size());
  for (std::size_t i = 0; i < a.ballots.size(); ++i)
    EXPECT_EQ(a.ballots[i].order(), b.ballots[i].order());
  EXPECT_EQ(a.measures, b.measures);
  EXPECT_EQ(a.scores, b.scores);
  EXPECT_EQ(a.winner, b.winner);
  EXPECT_EQ(a.action, b.action);  // bit for bit
  ASSERT_EQ(a.vetoes.size(), b.vetoes.size());
  for (std::size_t i = 0; i < a.vetoes.size(); ++i)
    EXPECT_EQ(a.vetoes[i].removed, b.vetoes[i].removed);
}

TEST(ActionSelector, SameSeedSameDecision) {
  for (const char* method :
       {"median", "uniform", "normal-current", "closest-current", "proposer"}) {
    Options o = scenario_options();
    o.vote.tiebreak = intervote::TieBreak::random;
    o.select.method = intervote::core_registry().make_selector(method);
    o.vote.seed = 42;
    const ActionSelector selector(kMotion, o);
    const Point current{1, 25};
    const Decision a = selector.decide(scenario(), current);
    const Decision b = selector.decide(scenario(), current);
    const Decision c = selector.decide(scenario(), current, 42);  // explicit seed, same value
    SCOPED_TRACE(method);
    expect_same(a, b);
    expect_same(a, c);
  }
}

TEST(ActionSelector, SameDecisionFromSeveralThreads) {
  Options o = scenario_options();
  o.vote.tiebreak = intervote::TieBreak::random;
  o.select.method = std::make_shared<const intervote::NormalCurrentSelector>();
  const ActionSelector selector(kMotion, o);
  const std::vector<Behavior> bs = scenario();
  const Point current{1, 25};
  std::vector<Decision> expected;
  for (std::uint64_t seed = 0; seed < 40; ++seed)
    expected.push_back(selector.decide(bs, current, seed));
  std::vector<std::vector<Decision>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] {
      for (std::uint64_t seed = 0; seed < 40; ++seed)
        got[t].push_back(selector.decide(bs, current, seed));
    });
  for (auto& th : threads)
    th.join();
  for (const auto& run : got)
    for (std::size_t i = 0; i < expected.size(); ++i)
      expect_same(run[i], expected[i]);
}

TEST(ActionSelector, RandomTieBreakChoosesAmongTheTiedBySeed) {
  Options o = scenario_options();
  o.vote.tiebreak = intervote::TieBreak::random;
  const ActionSelector selector(kMotion, o);
  std::set<std::size_t> winners;
  for (std::uint64_t seed = 0; seed < 64; ++seed) {
    const Decision d = selector.decide(scenario(), std::nullopt, seed);
    winners.insert(*d.winner);
    EXPECT_EQ(d.winner, selector.decide(scenario(), std::nullopt, seed).winner);
  }
  EXPECT_EQ(winners, (std::set<std::size_t>{1, 2}));  // item 0 scored 7, never wins
}

TEST(ActionSelector, UniformSelectionVariesWithTheSeedAndStaysInTheWinner) {
  Options o = scenario_options();
  o.select.method = std::make_shared<const intervote::UniformSelector>();
  const ActionSelector selector(kMotion, o);
  std::set<double> headings;
  for (std::uint64_t seed = 0; seed < 32; ++seed) {
    const Decision d = selector.decide(scenario(), std::nullopt, seed);
    ASSERT_TRUE(d.action.has_value());
    EXPECT_TRUE(d.agenda[*d.winner].region->contains(*d.action));
    EXPECT_EQ((*d.action)[0], 1);
    headings.insert((*d.action)[1]);
  }
  EXPECT_GT(headings.size(), 16u);
}

TEST(ActionSelector, EveryAlternativeRemovedIsALockedDecision) {
  std::vector<Behavior> bs = scenario();
  bs.push_back({"Wall", {}, {restrict_box(kMotion, {}, Mode::forbid)}});  // forbids everything
  const Decision d = ActionSelector(kMotion, scenario_options()).decide(bs);
  EXPECT_TRUE(d.agenda.empty());
  EXPECT_FALSE(d.winner.has_value());
  EXPECT_FALSE(d.action.has_value());
  EXPECT_TRUE(d.locked());
  EXPECT_TRUE(d.scores.empty());
  ASSERT_EQ(d.ballots.size(), 4u);  // every behaviour still casts an (empty) ballot
  ASSERT_EQ(d.vetoes.size(), 3u);
  EXPECT_EQ(d.vetoes[2].behavior, 3u);
  EXPECT_EQ(d.vetoes[2].removed, 3u);
}

TEST(ActionSelector, NoProposalAtAllIsLocked) {
  const Decision d = ActionSelector(kMotion, scenario_options()).decide({{"idle", {}, {}}});
  EXPECT_TRUE(d.locked());
  EXPECT_TRUE(d.agenda.empty());
}

TEST(ActionSelector, VetoesCountRemovalsOnceByTheRemovingRestriction) {
  // Alternatives [0,2], [3,4], [6,8], [9,10]. R0 forbid [0,5] empties the first two; R1 forbid
  // [0,8.5] empties only [6,8] (the others are already gone); R2 keep [9.5,10] cuts [9,10]
  // without emptying it.
  const std::vector<Behavior> bs{
      {"a", {alt(kLine, {{"x", {0, 2}}})}, {}},
      {"b", {alt(kLine, {{"x", {3, 4}}})}, {}},
      {"c", {alt(kLine, {{"x", {6, 8}}})}, {}},
      {"d", {alt(kLine, {{"x", {9, 10}}})}, {}},
      {"critic",
       {},
       {restrict_box(kLine, {{"x", {0, 5}}}, Mode::forbid),
        restrict_box(kLine, {{"x", {0, 8.5}}}, Mode::forbid),
        restrict_box(kLine, {{"x", {9.5, 10}}}, Mode::keep)}},
  };
  Options o = scenario_options();
  const Decision d = ActionSelector(kLine, o).decide(bs);
  ASSERT_EQ(d.vetoes.size(), 3u);
  EXPECT_EQ(d.vetoes[0].removed, 2u);
  EXPECT_EQ(d.vetoes[1].removed, 1u);
  EXPECT_EQ(d.vetoes[2].removed, 0u);
  for (const auto& v : d.vetoes)
    EXPECT_EQ(v.behavior, 4u);
  ASSERT_EQ(d.agenda.size(), 1u);
  EXPECT_EQ(d.agenda[0].behavior, 3u);
  EXPECT_EQ(d.agenda[0].hull, (Box{{9.5, 10}}));
  EXPECT_EQ(*d.winner, 0u);
  EXPECT_EQ(*d.action, (Point{9.75}));
}

TEST(ActionSelector, AgendaCapOnProposals) {
  Options o = scenario_options();
  o.agenda_cap = 2;
  EXPECT_THROW(ActionSelector(kMotion, o).decide(scenario()), LimitError);
  o.agenda_cap = 3;
  EXPECT_NO_THROW(ActionSelector(kMotion, o).decide(scenario()));
  o.agenda_cap = 0;
  EXPECT_THROW(ActionSelector(kMotion, o), InputError);
}

TEST(ActionSelector, MedianBeforeVoteReplacesEntriesByTheirMedians) {
  Options o = scenario_options();
  o.before = intervote::BeforeVote::median;
  const Decision d = ActionSelector(kMotion, o).decide(scenario());
  ASSERT_EQ(d.agenda.size(), 3u);
  // Medians: [1,2.5] x [80,40] -> (1.75, 240); (1, 30); (0.5, 160).
  EXPECT_EQ(d.agenda[0].hull, (Box{{1.75, 1.75}, {240, 240}}));
  EXPECT_EQ(d.agenda[1].hull, (Box{{1, 1}, {30, 30}}));
  EXPECT_EQ(d.agenda[2].hull, (Box{{0.5, 0.5}, {160, 160}}));
}

TEST(ActionSelector, WholeCircleMedianAtTheCurrentHeading) {
  // GoFast wants speed [1, 3] at any heading; with no restriction its entry spans the whole
  // circle. Its median heads south (180) in the paper's reading, 37 (the current heading) with
  // the option; Goal's arc [20, 40] keeps its midpoint 30 either way. Both before the vote and
  // in the median selector after it.
  const std::vector<Behavior> b{{"GoFast", {alt(kMotion, {{"speed", {1, 3}}})}, {}},
                                {"Goal", {alt(kMotion, {{"heading", {20, 40}}})}, {}}};
  const intervote::Point current{0.5, 37};
  Options o = scenario_options();
  o.before = intervote::BeforeVote::median;
  Decision d = ActionSelector(kMotion, o).decide(b, current, 1);
  ASSERT_EQ(d.agenda.size(), 2u);
  EXPECT_EQ(d.agenda[0].hull, (Box{{2, 2}, {180, 180}}));
  EXPECT_EQ(d.agenda[1].hull, (Box{{1.5, 1.5}, {30, 30}}));
  o.median_whole_circle = intervote::WholeCircleMedian::current;
  d = ActionSelector(kMotion, o).decide(b, current, 1);
  EXPECT_EQ(d.agenda[0].hull, (Box{{2, 2}, {37, 37}}));
  EXPECT_EQ(d.agenda[1].hull, (Box{{1.5, 1.5}, {30, 30}}));
  // After the vote: GoFast's entry as the only one.
  Options after = scenario_options();
  const std::vector<Behavior> alone{b[0]};
  EXPECT_EQ(ActionSelector(kMotion, after).decide(alone, current, 1).action,
            (intervote::Point{2, 180}));
  after.median_whole_circle = intervote::WholeCircleMedian::current;
  EXPECT_EQ(ActionSelector(kMotion, after).decide(alone, current, 1).action,
            (intervote::Point{2, 37}));
}

TEST(ActionSelector, BadInputThrowsInputError) {
  const ActionSelector selector(kMotion, scenario_options());
  EXPECT_THROW(selector.decide(scenario(), Point{4, 0}), InputError);    // speed outside [0,3]
  EXPECT_THROW(selector.decide(scenario(), Point{1, 400}), InputError);  // heading outside
  EXPECT_THROW(selector.decide(scenario(), Point{1}), InputError);       // wrong size
  EXPECT_THROW(selector.decide(scenario(), Point{std::nan(""), 0}), InputError);
  // lo > hi on a linear component, built directly in C++.
  std::vector<Behavior> bs = scenario();
  bs[0].proposals[0].box[0] = {2, 1};
  EXPECT_THROW(selector.decide(bs), InputError);
  // A proposal outside the domain.
  bs = scenario();
  bs[0].proposals[0].box[0] = {1, 4};
  EXPECT_THROW(selector.decide(bs), InputError);
  // A missing restriction.
  bs = scenario();
  bs[2].restrictions.push_back(nullptr);
  EXPECT_THROW(selector.decide(bs), InputError);
  // From user bounds: lo > hi, unknown component, outside the domain.
  EXPECT_THROW(alt(kMotion, {{"speed", {2, 1}}}), InputError);
  EXPECT_THROW(alt(kMotion, {{"turn", {0, 1}}}), InputError);
  EXPECT_THROW(alt(kMotion, {{"speed", {0, 3.5}}}), InputError);
  // No selector or rule.
  Options o = scenario_options();
  o.select.method = nullptr;
  EXPECT_THROW(ActionSelector(kMotion, o), InputError);
  o = scenario_options();
  o.vote.rule = nullptr;
  EXPECT_THROW(ActionSelector(kMotion, o), InputError);
  // indifference "current" without a current value.
  o = scenario_options();
  o.indifference = intervote::Indifference::current;
  EXPECT_THROW(ActionSelector(kMotion, o).decide(scenario()), InputError);
}

TEST(ActionSelector, BadInputNamesTheField) {
  const ActionSelector selector(kMotion, scenario_options());
  try {
    selector.decide(scenario(), Point{4, 0});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.field().find("speed"), std::string::npos) << e.what();
  }
}

TEST(Presets, TheSixMethods) {
  EXPECT_EQ(intervote::preset_names().size(), 6u);
  for (auto name : intervote::preset_names())
    EXPECT_NO_THROW(intervote::preset(name));
  EXPECT_EQ(intervote::preset("no-indiff-1").indifference, intervote::Indifference::current);
  EXPECT_EQ(intervote::preset("no-indiff-1").alternatives, intervote::AlternativeForm::discrete);
  EXPECT_EQ(intervote::preset("product").indifference, intervote::Indifference::joker);
  EXPECT_EQ(intervote::preset("median-before").before, intervote::BeforeVote::median);
  const auto one_of_result = intervote::preset("one-of-result").select.method;
  EXPECT_EQ(one_of_result->name(), "normal-current");
  EXPECT_EQ(one_of_result->parameters(),
            (intervote::Parameters{
                {"sigma", 0.1}, {"budget", std::int64_t{1000}}, {"centre", std::string("point")}}));
  EXPECT_EQ(intervote::preset("median-after").select.method->name(), "median");
  EXPECT_EQ(intervote::preset("median-after").vote.rule->name(), "inverse-borda");
  EXPECT_THROW(intervote::preset("median-during"), InputError);
}

}  // namespace