// Tie-break (docs/design.md §3.6): first is the lowest index; random is seeded and picks among the
// tied only.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "intervote/error.hpp"
#include "intervote/random.hpp"
#include "intervote/vote/tie_break.hpp"

namespace {

using intervote::pick_winner;
using intervote::Rng;
using intervote::TieBreak;

TEST(TieBreak, FirstPicksTheLowestTiedIndex) {
  Rng rng(7);
  EXPECT_EQ(pick_winner({3, 1, 2, 1, 1}, true, TieBreak::first, rng), 1u);
  EXPECT_EQ(pick_winner({3, 1, 2, 3}, false, TieBreak::first, rng), 0u);  // highest wins
  EXPECT_EQ(pick_winner({5}, true, TieBreak::first, rng), 0u);
  EXPECT_FALSE(pick_winner({}, true, TieBreak::first, rng).has_value());
}

TEST(TieBreak, UniqueBestNeedsNoTieBreak) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Rng rng(seed);
    EXPECT_EQ(pick_winner({3, 1, 2}, true, TieBreak::random, rng), 1u);
  }
}

TEST(TieBreak, RandomIsDeterministicForASeed) {
  const std::vector<double> scores{3, 1, 2, 1, 1, 4, 1};
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    Rng a(seed), b(seed);
    EXPECT_EQ(pick_winner(scores, true, TieBreak::random, a),
              pick_winner(scores, true, TieBreak::random, b));
  }
}

TEST(TieBreak, RandomPicksEveryTiedIndexAndNothingElse) {
  const std::vector<double> scores{3, 1, 2, 1, 1, 4, 1};  // tied best: 1, 3, 4, 6
  std::map<std::size_t, int> seen;
  const int n = 4000;
  for (std::uint64_t seed = 0; seed < static_cast<std::uint64_t>(n); ++seed) {
    Rng rng(seed);
    seen[*pick_winner(scores, true, TieBreak::random, rng)]++;
  }
  std::set<std::size_t> keys;
  for (const auto& [k, count] : seen)
    keys.insert(k);
  EXPECT_EQ(keys, (std::set<std::size_t>{1, 3, 4, 6}));
  for (const auto& [k, count] : seen) {  // about n/4 each
    EXPECT_GT(count, n / 4 - 200) << k;
    EXPECT_LT(count, n / 4 + 200) << k;
  }
}

TEST(TieBreak, RandomWithHigherWins) {
  std::set<std::size_t> keys;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Rng rng(seed);
    keys.insert(*pick_winner({5, 1, 5, 2}, false, TieBreak::random, rng));
  }
  EXPECT_EQ(keys, (std::set<std::size_t>{0, 2}));
}

TEST(TieBreak, Parse) {
  EXPECT_EQ(intervote::parse_tie_break("first", "f"), TieBreak::first);
  EXPECT_EQ(intervote::parse_tie_break("random", "f"), TieBreak::random);
  EXPECT_THROW(intervote::parse_tie_break("last", "f"), intervote::InputError);
}

TEST(Rng, SameSeedSameSequence) {
  Rng a(123), b(123), c(124);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
    differs = differs || x != c.uniform();
  }
  EXPECT_TRUE(differs);
  for (int i = 0; i < 1000; ++i)
    EXPECT_LT(a.index(7), 7u);
}

}  // namespace
