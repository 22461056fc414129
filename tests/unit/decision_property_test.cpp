// Property tests of the whole pipeline on random scenarios (fixed seeds): determinism, canonical
// agenda order, ballots consistent with measures, Inverse Borda totals, and an action inside the
// winning region that every restriction admits.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "intervote/io/registry.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "property_support.hpp"

namespace {

using namespace ivprop;

// ---- the pipeline on random scenarios -----------------------------------------------------------

TEST(Property, RandomDecisions) {
  using intervote::ActionSelector;
  using intervote::Alternative;
  using intervote::Behavior;
  using intervote::Options;
  const char* selectors[] = {"median", "uniform", "normal-current", "closest-current", "proposer"};
  const intervote::SplitPolicy splits[] = {
      intervote::SplitPolicy::pieces, intervote::SplitPolicy::boxes, intervote::SplitPolicy::whole,
      intervote::SplitPolicy::best_piece};
  const intervote::Measure measures[] = {
      intervote::Measure::hausdorff, intervote::Measure::dissemblance, intervote::Measure::median};
  int decided = 0;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    Gen g(seed * 7919);
    const auto dom = random_domain(g, true);
    const Domain& d = *dom;
    std::vector<Behavior> bs;
    std::vector<std::shared_ptr<BoxRestriction>> all;
    const long nb = g.integer(1, 4);
    for (long b = 0; b < nb; ++b) {
      Behavior beh{"b" + std::to_string(b), {}, {}};
      if (g.chance(0.85)) {
        Alternative alt{random_proposal(g, d, true), intervote::Flags(d.size(), false)};
        for (std::size_t i = 0; i < d.size(); ++i)
          if (g.chance(0.2)) {
            alt.box[i] = {d[i].min, d[i].max};
            alt.indifferent[i] = true;
          }
        beh.proposals.push_back(alt);
      }
      const long nr = g.integer(0, 2);
      for (long r = 0; r < nr; ++r) {
        all.push_back(random_restriction(g, dom, true));
        beh.restrictions.push_back(all.back());
      }
      bs.push_back(std::move(beh));
    }
    Options o;
    o.select.method = intervote::core_registry().make_selector(selectors[g.integer(0, 4)]);
    o.split = splits[g.integer(0, 3)];
    o.preference.measure = measures[g.integer(0, 2)];
    o.preference.scale = g.chance(0.3) ? intervote::Scale::pair : intervote::Scale::domain;
    const intervote::Combine combines[] = {intervote::Combine::sum, intervote::Combine::max,
                                           intervote::Combine::euclidean};
    o.preference.combine = combines[g.integer(0, 2)];
    o.vote.tiebreak = g.chance(0.5) ? intervote::TieBreak::first : intervote::TieBreak::random;
    o.vote.seed = seed;
    Point current;
    for (const Component& c : d.components())
      current.push_back(c.circular ? c.min + mod(value(g, true, c.min, c.max) - c.min, c.width())
                                   : value(g, true, c.min, c.max));
    SCOPED_TRACE("decision seed " + std::to_string(seed));
    const ActionSelector selector(dom, o);
    const auto dec = selector.decide(bs, current);
    const auto again = selector.decide(bs, current);
    EXPECT_EQ(dec.action, again.action);
    EXPECT_EQ(dec.scores, again.scores);

    const std::size_t n = dec.agenda.size();
    ASSERT_EQ(dec.ballots.size(), bs.size());
    // Average ties: every ballot hands out 1 + 2 + ... + n.
    double total = 0;
    for (double s : dec.scores)
      total += s;
    const double nd = static_cast<double>(n);
    EXPECT_DOUBLE_EQ(total, static_cast<double>(bs.size()) * nd * (nd + 1) / 2);
    // Canonical agenda order.
    for (std::size_t i = 1; i < n; ++i) {
      const auto& p = dec.agenda[i - 1];
      const auto& q = dec.agenda[i];
      EXPECT_LE(p.behavior, q.behavior);
      if (p.behavior == q.behavior) {
        bool ordered = true;
        for (std::size_t c = 0; c < d.size(); ++c)
          if (p.hull[c].lo != q.hull[c].lo) {
            ordered = p.hull[c].lo < q.hull[c].lo;
            break;
          }
        EXPECT_TRUE(ordered) << "agenda items " << i - 1 << " and " << i;
      }
    }
    // Measures are normalised per component: 0 <= m <= number of components.
    for (const auto& row : dec.measures)
      for (double x : row) {
        EXPECT_GE(x, 0.0);
        EXPECT_LE(x, static_cast<double>(d.size()) + 1e-12);
      }
    // Each ballot ranks every item once, in non-decreasing measure.
    for (std::size_t b = 0; b < dec.ballots.size(); ++b) {
      std::vector<int> seen(n, 0);
      double prev_max = -1;
      for (const auto& group : dec.ballots[b].order()) {
        double lo = 1e300, hi = -1e300;
        for (std::size_t i : group) {
          ASSERT_LT(i, n);
          ++seen[i];
          lo = std::min(lo, dec.measures[b][i]);
          hi = std::max(hi, dec.measures[b][i]);
        }
        EXPECT_LE(hi - lo, 1e-9 * std::max(1.0, hi)) << "a tie group spans distinct measures";
        EXPECT_LT(prev_max, lo) << "ballot out of order";
        prev_max = hi;
      }
      for (int c : seen)
        EXPECT_EQ(c, 1);
    }
    if (n == 0) {
      EXPECT_TRUE(dec.locked());
      continue;
    }
    ++decided;
    ASSERT_TRUE(dec.winner.has_value());
    const double best = *std::min_element(dec.scores.begin(), dec.scores.end());
    EXPECT_EQ(dec.scores[*dec.winner], best);
    ASSERT_TRUE(dec.action.has_value());
    const auto& w = dec.agenda[*dec.winner];
    EXPECT_TRUE(w.region->contains(*dec.action));
    for (const auto& r : all)
      EXPECT_TRUE(r->admits(*dec.action));
    const Box& own = bs[w.behavior].proposals[w.proposal].box;
    for (std::size_t i = 0; i < d.size(); ++i)
      EXPECT_TRUE(member(d[i], own[i], (*dec.action)[i], 0));
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(decided, 300);  // the generator is not degenerate
}

}  // namespace
