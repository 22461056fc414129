// Inverse Borda (the paper's §3.1.2 and §3.4, docs/design.md §3.5): its worked examples exactly as
// printed, and the three tie policies.

#include <gtest/gtest.h>

#include "intervote/error.hpp"
#include "intervote/io/registry.hpp"
#include "intervote/random.hpp"
#include "intervote/vote/inverse_borda.hpp"
#include "intervote/vote/tie_break.hpp"

namespace {

using intervote::Ballot;
using intervote::InverseBorda;
using intervote::Ties;
using Scores = std::vector<double>;

std::size_t winner(const Scores& s) {
  intervote::Rng rng(0);
  return *intervote::pick_winner(s, true, intervote::TieBreak::first, rng);
}

TEST(InverseBorda, PaperThreeAlternatives) {
  // A = 0, B = 1, C = 2. M1: A > B > C; M2: B > A > C; M3: C > B > A.
  // A: 1 + 2 + 3 = 6, B: 2 + 1 + 2 = 5, C: 3 + 3 + 1 = 7.
  const std::vector<Ballot> ballots{{{{0}, {1}, {2}}}, {{{1}, {0}, {2}}}, {{{2}, {1}, {0}}}};
  const InverseBorda rule;
  const Scores s = rule.scores(ballots, 3);
  EXPECT_EQ(s, (Scores{6, 5, 7}));
  EXPECT_TRUE(rule.lower_wins());
  EXPECT_EQ(winner(s), 1u);  // B
}

TEST(InverseBorda, PaperFiveAlternativesWithClones) {
  // A = 0, A1 = 1, A2 = 2, B = 3, C = 4.
  // M1: A2 > A1 > A > B > C; M2: B > A2 > A1 > A > C; M3: C > B > A2 > A1 > A.
  // A: 3 + 4 + 5 = 12, A1: 2 + 3 + 4 = 9, A2: 1 + 2 + 3 = 6, B: 4 + 1 + 2 = 7, C: 5 + 5 + 1 = 11.
  const std::vector<Ballot> ballots{
      {{{2}, {1}, {0}, {3}, {4}}}, {{{3}, {2}, {1}, {0}, {4}}}, {{{4}, {3}, {2}, {1}, {0}}}};
  const Scores s = InverseBorda().scores(ballots, 5);
  EXPECT_EQ(s, (Scores{12, 9, 6, 7, 11}));
  EXPECT_EQ(winner(s), 2u);  // A2
}

TEST(InverseBorda, TiePolicies) {
  const std::vector<Ballot> ballots{{{{0}, {1, 2}, {3}}}};
  EXPECT_EQ(InverseBorda(Ties::average).scores(ballots, 4), (Scores{1, 2.5, 2.5, 4}));
  EXPECT_EQ(InverseBorda(Ties::min).scores(ballots, 4), (Scores{1, 2, 2, 4}));
  EXPECT_EQ(InverseBorda(Ties::dense).scores(ballots, 4), (Scores{1, 2, 2, 3}));
}

TEST(InverseBorda, AverageHandsOutTheSameTotalPerBallot) {
  // 1 + 2 + 3 + 4 + 5 = 15 whatever the ties.
  const std::vector<Ballot> ballots{{{{0, 1, 2}, {3, 4}}}};
  const Scores s = InverseBorda(Ties::average).scores(ballots, 5);
  EXPECT_EQ(s, (Scores{2, 2, 2, 4.5, 4.5}));
  EXPECT_EQ(s[0] + s[1] + s[2] + s[3] + s[4], 15.0);
  EXPECT_EQ(InverseBorda(Ties::min).scores(ballots, 5), (Scores{1, 1, 1, 4, 4}));
  EXPECT_EQ(InverseBorda(Ties::dense).scores(ballots, 5), (Scores{1, 1, 1, 2, 2}));
}

TEST(InverseBorda, AllTiedAndNoBallots) {
  EXPECT_EQ(InverseBorda().scores({{{{0, 1, 2}}}}, 3), (Scores{2, 2, 2}));
  EXPECT_EQ(InverseBorda().scores({}, 2), (Scores{0, 0}));
  EXPECT_TRUE(InverseBorda().scores({{}}, 0).empty());
}

TEST(InverseBorda, MalformedBallotsThrow) {
  EXPECT_THROW(InverseBorda().scores({{{{0}, {5}}}}, 2), intervote::InputError);
  EXPECT_THROW(InverseBorda().scores({{{{0}}}}, 2), intervote::InputError);
}

// By name from the registry, the tie policy a parameter; the rule describes itself back.
TEST(VotingRule, FromTheRegistry) {
  const intervote::Registry& registry = intervote::core_registry();
  auto r = registry.make_rule("inverse-borda", {{"ties", std::string("min")}});
  EXPECT_EQ(r->name(), "inverse-borda");
  EXPECT_EQ(r->parameters(), (intervote::Parameters{{"ties", std::string("min")}}));
  EXPECT_EQ(r->scores({{{{0}, {1, 2}, {3}}}}, 4), (Scores{1, 2, 2, 4}));
  EXPECT_THROW(registry.make_rule("plurality-of-one"), intervote::InputError);
  EXPECT_EQ(intervote::parse_ties("dense", "f"), Ties::dense);
  EXPECT_THROW(intervote::parse_ties("max", "f"), intervote::InputError);
}

}  // namespace
