// Ballots from measures (DESIGN §3.4): smaller is better, ties within the tolerance share a
// group, groups keep agenda order.

#include <gtest/gtest.h>

#include "intervote/ballot.hpp"

namespace {

using Groups = std::vector<std::vector<std::size_t>>;

Groups rank(const std::vector<double>& m) {
  return intervote::rank_by_measure(m).order();
}

TEST(Ballot, StrictOrderSmallestFirst) {
  EXPECT_EQ(rank({0.3, 0.1, 0.2}), (Groups{{1}, {2}, {0}}));
}

TEST(Ballot, EqualMeasuresTieInAgendaOrder) {
  EXPECT_EQ(rank({2.0 / 3, 1.0 / 6, 2.0 / 3}), (Groups{{1}, {0, 2}}));
  EXPECT_EQ(rank({0.5, 0.5, 0.5, 0.5}), (Groups{{0, 1, 2, 3}}));
}

TEST(Ballot, TieWithinTolerance) {
  // 0.1 + 0.2 != 0.3 in floating point, but they tie.
  EXPECT_EQ(rank({0.1 + 0.2, 0.3, 0.0}), (Groups{{2}, {0, 1}}));
  EXPECT_EQ(rank({1.0, 1.0 + 0.5e-9, 1.0 + 5e-9}), (Groups{{0, 1}, {2}}));
}

TEST(Ballot, GroupsChainOnTheirFirstMeasureOnly) {
  // 0.6e-9 ties with 0; 1.2e-9 is more than 1e-9 from the group's first (0): a new group.
  EXPECT_EQ(rank({1.2e-9, 0.6e-9, 0.0}), (Groups{{1, 2}, {0}}));
}

TEST(Ballot, Empty) {
  EXPECT_TRUE(rank({}).empty());
}

}  // namespace
