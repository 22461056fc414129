// Clone-aware aggregation: the paper's count rewards a proposal for being split, best and share
// do not.
#include <gtest/gtest.h>

#include <cmath>

#include "intervote/error.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "intervote/vote/clones.hpp"
#include "intervote/vote/inverse_borda.hpp"

namespace {

using namespace intervote;

Ballot strict(std::initializer_list<std::size_t> order) {
  Ballot b;
  for (std::size_t a : order)
    b.add(a);
  return b;
}

CloneVote vote(Clones c, const std::vector<Ballot>& ballots, const std::vector<std::size_t>& g) {
  Rng rng(1);
  const std::vector<std::vector<double>> m(ballots.size(), std::vector<double>(g.size(), 0.0));
  return vote_with_clones(InverseBorda(), c, ballots, m, g, TieBreak::first, rng);
}

// Four behaviours rank a, b, c (A: a b c, B: b a c, C: a c b, D: c b a): Inverse Borda gives
// a 7, b 8, c 9 and elects a. Split b into b1, b2 (each behaviour ranks them together, b1
// first): a 9, b1 8, b2 12, c 11 under count -- the split proposal wins. Under best and share
// the proposal b stands where it stood, and a still wins.
TEST(Clones, SplittingAProposalChangesTheCountWinnerOnly) {
  // Unsplit: a = 0, b = 1, c = 2.
  const std::vector<Ballot> whole{strict({0, 1, 2}), strict({1, 0, 2}), strict({0, 2, 1}),
                                  strict({2, 1, 0})};
  const CloneVote unsplit = vote(Clones::count, whole, {0, 1, 2});
  EXPECT_EQ(unsplit.scores, (std::vector<double>{7, 8, 9}));
  EXPECT_EQ(unsplit.winner, 0u);
  // Split: a = 0, b1 = 1, b2 = 2, c = 3; b1 and b2 are one proposal.
  const std::vector<Ballot> split{strict({0, 1, 2, 3}), strict({1, 2, 0, 3}), strict({0, 3, 1, 2}),
                                  strict({3, 1, 2, 0})};
  const std::vector<std::size_t> groups{0, 1, 1, 2};
  const CloneVote count = vote(Clones::count, split, groups);
  EXPECT_EQ(count.scores, (std::vector<double>{9, 8, 12, 11}));
  EXPECT_EQ(count.winner, 1u);  // b1
  for (Clones c : {Clones::best, Clones::share}) {
    const CloneVote v = vote(c, split, groups);
    EXPECT_EQ(v.scores, (std::vector<double>{7, 8, 8, 9})) << to_string(c);
    EXPECT_EQ(v.winner, 0u) << to_string(c);
  }
}

// When the split proposal wins, the piece is elected among its pieces by the same rule on the
// ballots restricted to them: b2 is ranked above b1 by three of four behaviours.
TEST(Clones, ThePieceIsElectedAmongTheWinningProposalsPieces) {
  // a = 0, b1 = 1, b2 = 2; everyone prefers b to a, three of four prefer b2 to b1.
  const std::vector<Ballot> b{strict({2, 1, 0}), strict({2, 1, 0}), strict({1, 2, 0}),
                              strict({2, 0, 1})};
  for (Clones c : {Clones::best, Clones::share}) {
    const CloneVote v = vote(c, b, {0, 1, 1});
    EXPECT_EQ(v.winner, 2u) << to_string(c);
    EXPECT_EQ(v.scores[1], v.scores[2]);  // pieces carry their proposal's score
  }
}

TEST(Clones, Parse) {
  EXPECT_EQ(parse_clones("best", "vote.clones"), Clones::best);
  EXPECT_THROW(parse_clones("some", "vote.clones"), InputError);
}

// Through the selector: with no proposal split, best and share decide exactly as count; with
// splits, the pieces of one proposal share one score and the winner's proposal has the best.
TEST(Clones, DecisionsWithAndWithoutSplits) {
  const auto d = std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 3, false}, {"heading", 0, 360, true}});
  Rng rng(5);
  int unsplit = 0, with_split = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Behavior> behaviors;
    for (std::size_t k = 0, nb = 2 + rng.index(3); k < nb; ++k) {
      const double s = rng.uniform(0, 1.5), h = rng.uniform(0, 360);
      Behavior b{"b" + std::to_string(k),
                 {Alternative::from_bounds(
                     *d, {{"speed", {s, s + 1.5}}, {"heading", {h, std::fmod(h + 60, 360)}}})},
                 {}};
      if (rng.uniform() < 0.5) {
        // A band of speeds at every heading: it splits the proposals it crosses.
        const double fs = rng.uniform(0.2, 2.6);
        b.restrictions.push_back(BoxRestriction::from_bounds(d, {{"speed", {fs, fs + 0.2}}},
                                                             BoxRestriction::Mode::forbid));
      }
      behaviors.push_back(std::move(b));
    }
    Options o;
    o.vote.seed = static_cast<std::uint64_t>(trial);
    const Decision count = ActionSelector(d, o).decide(behaviors);
    bool split = false;
    for (std::size_t i = 1; i < count.agenda.size(); ++i)
      split = split || (count.agenda[i].behavior == count.agenda[i - 1].behavior &&
                        count.agenda[i].proposal == count.agenda[i - 1].proposal);
    for (Clones c : {Clones::best, Clones::share}) {
      o.vote.clones = c;
      const Decision v = ActionSelector(d, o).decide(behaviors);
      if (!split) {
        EXPECT_EQ(v.scores, count.scores) << trial;
        EXPECT_EQ(v.winner, count.winner) << trial;
        EXPECT_EQ(v.action, count.action) << trial;
        continue;
      }
      ASSERT_TRUE(v.winner.has_value());
      for (std::size_t i = 0; i < v.agenda.size(); ++i) {
        if (v.agenda[i].behavior == v.agenda[*v.winner].behavior &&
            v.agenda[i].proposal == v.agenda[*v.winner].proposal) {
          EXPECT_EQ(v.scores[i], v.scores[*v.winner]);
        }
        EXPECT_GE(v.scores[i], v.scores[*v.winner]);  // Inverse Borda: the least wins
      }
    }
    (split ? with_split : unsplit) += 1;
  }
  EXPECT_GT(unsplit, 50);
  EXPECT_GT(with_split, 30);
}

}  // namespace
