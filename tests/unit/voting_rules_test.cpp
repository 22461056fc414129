// The voting rules beside Inverse Borda, on textbook profiles and on the property that tells
// them apart: a Condorcet winner is elected by Copeland, Schulze, Kemeny, Baldwin and Nanson,
// while Borda can miss it.
#include <gtest/gtest.h>

#include <string>

#include "intervote/error.hpp"
#include "intervote/io/registry.hpp"
#include "intervote/random.hpp"
#include "intervote/vote/approval_voting.hpp"
#include "intervote/vote/voting_rule.hpp"

namespace {

using namespace intervote;
using Scores = std::vector<double>;

// `k` copies of the strict ballot `order` (letters: A = alternative 0, ...).
void add(std::vector<Ballot>& out, int k, const std::string& order) {
  Ballot b;
  for (char c : order)
    b.add(static_cast<std::size_t>(c - 'A'));
  for (int i = 0; i < k; ++i)
    out.push_back(b);
}

// The registry's rule `name` (its defaults overlaid with `p`).
std::shared_ptr<const VotingRule> rule(std::string_view name, const Parameters& p = {}) {
  return core_registry().make_rule(name, p);
}

Scores scores(std::string_view name, const std::vector<Ballot>& ballots, std::size_t n) {
  return rule(name)->scores(ballots, n);
}

// Three ballots A > B > C and two B > C > A: A is the Condorcet winner (3 to 2 against each),
// Inverse Borda elects B (A 9, B 8, C 13 points).
std::vector<Ballot> condorcet_example() {
  std::vector<Ballot> b;
  add(b, 3, "ABC");
  add(b, 2, "BCA");
  return b;
}

TEST(VotingRules, BordaMissesTheCondorcetWinnerTheOthersElect) {
  const auto b = condorcet_example();
  EXPECT_EQ(scores("inverse-borda", b, 3), (Scores{9, 8, 13}));
  EXPECT_EQ(scores("plurality", b, 3), (Scores{3, 2, 0}));
  EXPECT_EQ(scores("copeland", b, 3), (Scores{2, 1, 0}));
  EXPECT_EQ(scores("schulze", b, 3), (Scores{2, 1, 0}));
  EXPECT_EQ(scores("kemeny", b, 3),
            (Scores{0, 1, 6}));  // rankings A>B>C cost 4, B>C>A 5, C first 10
  // Baldwin: C leaves (13), then A 7 against B 8. Nanson: C is above the mean 10, then B above 7.5.
  EXPECT_EQ(scores("baldwin", b, 3), (Scores{2, 1, 0}));
  EXPECT_EQ(scores("nanson", b, 3), (Scores{2, 1, 0}));
}

// The Tennessee capital example (Wikipedia, "Condorcet method", "Borda count", "Kemeny-Young
// method"): 42 Memphis > Nashville > Chattanooga > Knoxville, 26 N > C > K > M, 15 C > K > N > M,
// 17 K > C > N > M. Plurality elects Memphis; Nashville is the Condorcet winner, the Borda winner
// (Borda 126, 194, 173, 107) and heads the Kemeny ranking N > C > K > M (cost 207).
TEST(VotingRules, TennesseeCapital) {
  std::vector<Ballot> b;  // M = 0, N = 1, C = 2, K = 3
  auto ballots = [&](int k, const std::string& order) {
    Ballot x;
    for (char c : order)
      x.add(std::string("MNCK").find(c));
    for (int i = 0; i < k; ++i)
      b.push_back(x);
  };
  ballots(42, "MNCK");
  ballots(26, "NCKM");
  ballots(15, "CKNM");
  ballots(17, "KCNM");
  EXPECT_EQ(scores("inverse-borda", b, 4), (Scores{274, 206, 227, 293}));
  EXPECT_EQ(scores("plurality", b, 4), (Scores{42, 26, 15, 17}));
  EXPECT_EQ(scores("copeland", b, 4), (Scores{0, 3, 2, 1}));
  EXPECT_EQ(scores("schulze", b, 4), (Scores{0, 3, 2, 1}));
  // Kemeny: the extra disagreement of the best ranking headed by each (brute force over the 24
  // rankings: 48, 0, 36, 102 above the optimum 207).
  EXPECT_EQ(scores("kemeny", b, 4), (Scores{48, 0, 36, 102}));
  // Baldwin: K leaves (293), then M (216 against N 174, C 210), then C (168 against N 132).
  EXPECT_EQ(scores("baldwin", b, 4), (Scores{1, 3, 2, 0}));
  // Nanson: M and K are above the mean 250; then C (168) is above 150.
  EXPECT_EQ(scores("nanson", b, 4), (Scores{0, 2, 1, 0}));
}

// The Schulze method's example (Wikipedia, "Schulze method"; Schulze 2011): 45 voters over
// A..E; the strongest paths give E > A > C > B > D. Kemeny also elects E (brute force: the best
// rankings headed by A..E cost 1, 9, 2, 43, 0 more than the optimum).
TEST(VotingRules, SchulzeExample) {
  std::vector<Ballot> b;
  add(b, 5, "ACBED");
  add(b, 5, "ADECB");
  add(b, 8, "BEDAC");
  add(b, 3, "CABED");
  add(b, 7, "CAEBD");
  add(b, 2, "CBADE");
  add(b, 7, "DCEBA");
  add(b, 8, "EBADC");
  EXPECT_EQ(scores("schulze", b, 5), (Scores{3, 1, 2, 0, 4}));
  EXPECT_EQ(scores("kemeny", b, 5), (Scores{1, 9, 2, 43, 0}));
  EXPECT_EQ(scores("inverse-borda", b, 5), (Scores{127, 133, 136, 156, 123}));
}

// Ties in ballots: a plurality point shared by the alternatives tied first; a head-to-head tie
// is half a Copeland point.
TEST(VotingRules, NonStrictBallots) {
  const std::vector<Ballot> b{{{{0, 1}, {2}}}, {{{2}, {0}, {1}}}};
  EXPECT_EQ(scores("plurality", b, 3), (Scores{0.5, 0.5, 1}));
  // A-B: 1 to 0 (ballot 0 ties them); A-C 1:1; B-C 1:1.
  EXPECT_EQ(scores("copeland", b, 3), (Scores{1 + 0.5, 0 + 0.5, 0.5 + 0.5}));
}

// Approval and range read the measures: behaviour 0 measures (0, 0.05, 0.3), behaviour 1
// (0.2, 0.1, 0). Within 0.1: alternative 1 is approved by both. Range: (0, 1/6, 1) + (1, 1/2, 0).
TEST(VotingRules, ApprovalAndRangeReadTheMeasures) {
  const std::vector<std::vector<double>> m{{0, 0.05, 0.3}, {0.2, 0.1, 0}};
  const std::vector<Ballot> b{{{{0}, {1}, {2}}}, {{{2}, {1}, {0}}}};
  const Profile p{b, 3, &m};
  EXPECT_EQ(rule("approval")->scores(p), (Scores{1, 2, 1}));
  EXPECT_EQ(rule("approval", {{"approval", 0.0}})->scores(p), (Scores{1, 0, 1}));
  const Scores r = rule("range")->scores(p);
  EXPECT_DOUBLE_EQ(r[0], 1.0);
  EXPECT_DOUBLE_EQ(r[1], 1.0 / 6 + 0.5);
  EXPECT_DOUBLE_EQ(r[2], 1.0);
  EXPECT_TRUE(rule("range")->lower_wins());
  // Without measures (explicit ballots) they refuse, naming the rule's field.
  EXPECT_THROW(rule("approval")->scores(b, 3), InputError);
  EXPECT_THROW(rule("range")->scores(b, 3), InputError);
}

TEST(VotingRules, KemenyRefusesMoreThanItsLimit) {
  auto strict = [](std::size_t n) {  // one ballot, 0 > 1 > ... > n - 1
    std::vector<Ballot> b(1);
    for (std::size_t a = 0; a < n; ++a)
      b[0].add(a);
    return b;
  };
  EXPECT_THROW(scores("kemeny", strict(17), 17), LimitError);
  const Scores s = scores("kemeny", strict(16), 16);  // 2^16 subsets: fine
  EXPECT_EQ(s[0], 0);
  EXPECT_GT(s[15], 0);
}

TEST(VotingRules, FactoryAndBallotChecks) {
  for (const RuleEntry& e : core_registry().rules.entries())
    EXPECT_EQ(rule(e.name)->name(), e.name);
  try {
    rule("borda");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("schulze"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rule("approval", {{"approval", -1.0}}), InputError);
  EXPECT_THROW(ApprovalVoting(-1), InputError);
  // Every rule checks the ballots: twice the same alternative, one missing.
  for (const RuleEntry& e : core_registry().rules.entries()) {
    const std::string& n = e.name;
    EXPECT_THROW(rule(n)->scores({{{{0}, {0}}}}, 2), InputError);
    EXPECT_THROW(rule(n)->scores({{{{0}}}}, 2), InputError);
  }
}

// Random non-strict profiles: whenever a Condorcet winner exists (it beats every other head to
// head), Copeland, Schulze, Kemeny, Baldwin and Nanson (average ties) give it the unique best
// score. Inverse Borda misses it in some of them.
TEST(VotingRules, CondorcetWinnerProperty) {
  Rng rng(11);
  int with_winner = 0, borda_missed = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const std::size_t n = 3 + rng.index(4), voters = 1 + rng.index(9);
    std::vector<Ballot> b(voters);
    for (Ballot& ballot : b) {
      std::vector<std::size_t> perm(n);
      for (std::size_t a = 0; a < n; ++a)
        perm[a] = a;
      for (std::size_t a = n; a-- > 1;)
        std::swap(perm[a], perm[rng.index(a + 1)]);
      for (std::size_t a : perm) {
        ballot.add(a, !(ballot.empty() || rng.uniform() < 0.75));
      }
    }
    std::vector<std::vector<int>> d(n, std::vector<int>(n, 0));
    for (const Ballot& ballot : b) {
      std::vector<std::size_t> g(n);
      for (std::size_t k = 0; k < ballot.groups(); ++k)
        for (std::size_t a : ballot.group(k))
          g[a] = k;
      for (std::size_t x = 0; x < n; ++x)
        for (std::size_t y = 0; y < n; ++y)
          d[x][y] += g[x] < g[y] ? 1 : 0;
    }
    std::optional<std::size_t> winner;
    for (std::size_t x = 0; x < n && !winner; ++x) {
      bool beats_all = true;
      for (std::size_t y = 0; y < n; ++y)
        beats_all = beats_all && (x == y || d[x][y] > d[y][x]);
      if (beats_all) winner = x;
    }
    if (!winner) continue;
    ++with_winner;
    for (std::string_view name : {"copeland", "schulze", "kemeny", "baldwin", "nanson"}) {
      const auto r = rule(name);
      const Scores s = r->scores(b, n);
      for (std::size_t y = 0; y < n; ++y) {
        if (y == *winner) continue;
        EXPECT_TRUE(r->lower_wins() ? s[*winner] < s[y] : s[*winner] > s[y])
            << name << " trial " << trial;
      }
    }
    const Scores borda = scores("inverse-borda", b, n);
    for (std::size_t y = 0; y < n; ++y)
      if (y != *winner && borda[y] <= borda[*winner]) {
        ++borda_missed;
        break;
      }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(with_winner, 500);
  EXPECT_GT(borda_missed, 10);
}

}  // namespace
