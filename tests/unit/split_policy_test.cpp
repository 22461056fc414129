// Split policies and the agenda (docs/design.md §3.3): pieces, boxes, whole, best-piece on a ring
// and on a split strip; canonical agenda order; the agenda cap counting cells.

#include <gtest/gtest.h>

#include <memory>

#include "intervote/error.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "test_support.hpp"

namespace {

using intervote::ActionSelector;
using intervote::Alternative;
using intervote::Behavior;
using intervote::Box;
using intervote::BoxRestriction;
using intervote::Decision;
using intervote::Domain;
using intervote::LimitError;
using intervote::Options;
using intervote::Point;
using intervote::SplitPolicy;
using Mode = BoxRestriction::Mode;
using Groups = std::vector<std::vector<std::size_t>>;

const auto kSquare = std::make_shared<const Domain>(
    std::vector<intervote::Component>{{"x", 0, 10, false}, {"y", 0, 10, false}});

Alternative alt(const std::shared_ptr<const Domain>& d,
                const std::vector<std::pair<std::string, intervote::Interval>>& bounds) {
  return Alternative::from_bounds(*d, bounds);
}

intervote::RestrictionPtr restrict_box(
    const std::shared_ptr<const Domain>& d,
    const std::vector<std::pair<std::string, intervote::Interval>>& bounds, Mode mode) {
  return BoxRestriction::from_bounds(d, bounds, mode);
}

// The options of docs/examples/decide-basic.json: hausdorff, sum, average ties, first, median.
Options default_options() {
  Options o;
  o.preference.measure = intervote::Measure::hausdorff;
  o.preference.combine = intervote::Combine::sum;
  o.vote.tiebreak = intervote::TieBreak::first;
  return o;
}

std::vector<Behavior> ring_case() {
  return {{"all", {alt(kSquare, {{"x", {0, 10}}, {"y", {0, 10}}})}, {}},
          {"hole", {}, {restrict_box(kSquare, {{"x", {4, 6}}, {"y", {4, 6}}}, Mode::forbid)}}};
}

TEST(AgendaCap, CountsCellsWhileRestricting) {
  // The ring is 4 boxes: a cap of 3 is exceeded while restricting.
  Options o = default_options();
  o.agenda_cap = 3;
  EXPECT_THROW(ActionSelector(kSquare, o).decide(ring_case()), LimitError);
  o.agenda_cap = 4;
  EXPECT_NO_THROW(ActionSelector(kSquare, o).decide(ring_case()));
  o.split = SplitPolicy::boxes;  // 4 agenda entries are within a cap of 4
  EXPECT_EQ(ActionSelector(kSquare, o).decide(ring_case()).agenda.size(), 4u);
}

Decision decide_with(SplitPolicy p, const std::vector<Behavior>& bs) {
  Options o = default_options();
  o.split = p;
  return ActionSelector(kSquare, o).decide(bs);
}

TEST(SplitPolicy, RingIsOneConnectedPiece) {
  const Box square{{0, 10}, {0, 10}};
  for (SplitPolicy p : {SplitPolicy::pieces, SplitPolicy::whole, SplitPolicy::best_piece}) {
    const Decision d = decide_with(p, ring_case());
    SCOPED_TRACE(std::string(intervote::to_string(p)));
    ASSERT_EQ(d.agenda.size(), 1u);
    EXPECT_EQ(d.agenda[0].hull, square);
    EXPECT_EQ(d.agenda[0].region->size(), 4u);
    EXPECT_DOUBLE_EQ(d.agenda[0].region->measure(), 96.0);
    // The median of the hull, (5,5), lies in the hole: repaired to the ring, 1 away.
    ASSERT_TRUE(d.action.has_value());
    EXPECT_TRUE(d.agenda[0].region->contains(*d.action));
    EXPECT_NEAR(intervote::normalized_distance(*kSquare, *d.action, {5, 5}), 0.1, 1e-12);
  }
}

TEST(SplitPolicy, BoxesGivesEachCellInCanonicalOrder) {
  const Decision d = decide_with(SplitPolicy::boxes, ring_case());
  ASSERT_EQ(d.agenda.size(), 4u);
  EXPECT_EQ(d.agenda[0].hull, (Box{{0, 4}, {0, 10}}));
  EXPECT_EQ(d.agenda[1].hull, (Box{{4, 6}, {0, 4}}));
  EXPECT_EQ(d.agenda[2].hull, (Box{{4, 6}, {6, 10}}));
  EXPECT_EQ(d.agenda[3].hull, (Box{{6, 10}, {0, 10}}));
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(d.agenda[i].behavior, 0u);
    EXPECT_EQ(d.agenda[i].piece, i);
  }
  // The proposer's hausdorff to each: [0,4]x[0,10]: 6/10; [4,6]x[0,4]: 4/10 + 6/10;
  // [4,6]x[6,10]: 6/10 + 4/10; [6,10]x[0,10]: 6/10. The strip cells tie, the slab cells tie.
  EXPECT_EQ(d.ballots[0].order(), (Groups{{0, 3}, {1, 2}}));
  // "hole" proposes nothing: it ranks every cell equal.
  EXPECT_EQ(d.ballots[1].order(), (Groups{{0, 1, 2, 3}}));
  // Average ties: cells 0 and 3 get 1.5 + 2.5, cells 1 and 2 get 3.5 + 2.5.
  EXPECT_EQ(d.scores, (std::vector<double>{4, 6, 6, 4}));
  EXPECT_EQ(*d.winner, 0u);  // tie-break first
}

std::vector<Behavior> strip_case() {
  // [3,10] x [0,10] minus the strip x in [4,6]: pieces [3,4] x [0,10] and [6,10] x [0,10].
  return {{"right", {alt(kSquare, {{"x", {3, 10}}, {"y", {0, 10}}})}, {}},
          {"strip", {}, {restrict_box(kSquare, {{"x", {4, 6}}}, Mode::forbid)}}};
}

TEST(SplitPolicy, PiecesWholeAndBestPieceOnTwoPieces) {
  Decision d = decide_with(SplitPolicy::pieces, strip_case());
  ASSERT_EQ(d.agenda.size(), 2u);
  EXPECT_EQ(d.agenda[0].hull, (Box{{3, 4}, {0, 10}}));
  EXPECT_EQ(d.agenda[1].hull, (Box{{6, 10}, {0, 10}}));
  EXPECT_EQ(d.agenda[0].piece, 0u);
  EXPECT_EQ(d.agenda[1].piece, 1u);

  d = decide_with(SplitPolicy::whole, strip_case());
  ASSERT_EQ(d.agenda.size(), 1u);
  EXPECT_EQ(d.agenda[0].hull, (Box{{3, 10}, {0, 10}}));
  EXPECT_EQ(d.agenda[0].region->size(), 2u);
  // The hull's median (6.5, 5) is in the piece [6,10].
  EXPECT_EQ(*d.action, (Point{6.5, 5}));

  // best-piece: the proposer's hausdorff to [3,4] x [0,10] is max(0, 6)/10 = 0.6 and to
  // [6,10] x [0,10] is max(3, 0)/10 = 0.3: only [6,10] stays.
  d = decide_with(SplitPolicy::best_piece, strip_case());
  ASSERT_EQ(d.agenda.size(), 1u);
  EXPECT_EQ(d.agenda[0].hull, (Box{{6, 10}, {0, 10}}));
  EXPECT_EQ(*d.action, (Point{8, 5}));

  d = decide_with(SplitPolicy::boxes, strip_case());
  EXPECT_EQ(d.agenda.size(), 2u);
}

TEST(CanonicalOrder, BehaviourThenLowerBounds) {
  // Behaviour 0 proposes two alternatives; its pieces are ordered by hull lower bounds, whatever
  // order the proposals were given in.
  const std::vector<Behavior> bs{
      {"two", {alt(kSquare, {{"x", {7, 9}}}), alt(kSquare, {{"x", {1, 2}}})}, {}},
      {"one", {alt(kSquare, {{"x", {0, 1}}})}, {}}};
  const Decision d = decide_with(SplitPolicy::pieces, bs);
  ASSERT_EQ(d.agenda.size(), 3u);
  EXPECT_EQ(d.agenda[0].hull, (Box{{1, 2}, {0, 10}}));
  EXPECT_EQ(d.agenda[0].proposal, 1u);
  EXPECT_EQ(d.agenda[1].hull, (Box{{7, 9}, {0, 10}}));
  EXPECT_EQ(d.agenda[1].proposal, 0u);
  EXPECT_EQ(d.agenda[2].behavior, 1u);
}

TEST(CanonicalOrder, EqualHullsKeepProposalOrder) {
  const std::vector<Behavior> bs{
      {"twice", {alt(kSquare, {{"x", {1, 2}}}), alt(kSquare, {{"x", {1, 2}}})}, {}}};
  const Decision d = decide_with(SplitPolicy::pieces, bs);
  ASSERT_EQ(d.agenda.size(), 2u);
  EXPECT_EQ(d.agenda[0].proposal, 0u);
  EXPECT_EQ(d.agenda[1].proposal, 1u);
}

}  // namespace
