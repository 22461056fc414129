// Ballots from measures (docs/design.md §3.4): smaller is better, ties within tolerance share a
// group, groups keep agenda order.

#include <gtest/gtest.h>

#include "intervote/vote/ballot.hpp"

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

// The flat storage reads back as the groups it was given, whichever way it was built.
TEST(Ballot, FlatGroupsReadBackAsGiven) {
  using intervote::Ballot;
  const Ballot from_groups = Groups{{2}, {}, {0, 3}, {1}};  // the empty group ranks nothing
  Ballot added;
  added.add(2);
  added.add(0);
  added.add(3, true);
  added.add(1);
  Ballot by_group;
  for (const std::vector<std::size_t>& g : Groups{{2}, {0, 3}, {1}})
    by_group.add_group(g);
  for (const Ballot* b : std::initializer_list<const Ballot*>{&from_groups, &added, &by_group}) {
    EXPECT_EQ(b->order(), (Groups{{2}, {0, 3}, {1}}));
    ASSERT_EQ(b->groups(), 3u);
    EXPECT_EQ(std::vector<std::size_t>(b->group(1).begin(), b->group(1).end()),
              (std::vector<std::size_t>{0, 3}));
    EXPECT_EQ(std::vector<std::size_t>(b->ranked().begin(), b->ranked().end()),
              (std::vector<std::size_t>{2, 0, 3, 1}));
  }
  EXPECT_EQ(added, from_groups);
  EXPECT_FALSE(added == Ballot(Groups{{2}, {0}, {3}, {1}}));  // same order, other ties
  // The first alternative has no group to tie with: it opens one.
  Ballot first_tied;
  first_tied.add(4, true);
  EXPECT_EQ(first_tied.order(), (Groups{{4}}));
  // Past the inline capacity (8) the storage grows and reads back the same.
  std::vector<double> m(20);
  for (std::size_t i = 0; i < m.size(); ++i)
    m[i] = static_cast<double>((i * 7) % 5);
  EXPECT_EQ(
      rank(m),
      (Groups{{0, 5, 10, 15}, {3, 8, 13, 18}, {1, 6, 11, 16}, {4, 9, 14, 19}, {2, 7, 12, 17}}));
}

}  // namespace
