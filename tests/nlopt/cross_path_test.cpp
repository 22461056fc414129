// The cross-path property through the nonlinear route: random box-only scenarios
// decide the same through the box path (BoxRestriction) and the nonlinear path (the same boxes
// written as predicate strings, PredicateRestriction, the core's paving): the same pieces (hulls
// equal, exactly), the same measure, the same sets point by point, and the same decision
// (agenda hulls, scores, winner, action).
//
// Why exactly: the paving cuts cells at points of the domain's dyadic grid and turns a boundary
// cell that the set only touches into its face. The scenarios put proposal bounds on the grid
// min + width * k / 16 and restriction bounds on the odd points min + width * (2m + 1) / 64 (the
// level of the default tolerance 1/64, never a proposal bound), so every bound is a cell face.
// Two components: the default cell budget (2048) covers the boundaries of a plane at that
// tolerance, not of a 3-d box.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>

#include "intervote/io/registry.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/restriction/box_restriction.hpp"

namespace {

using namespace intervote;
using nlopt::PredicateRestriction;
using BMode = BoxRestriction::Mode;
using PMode = PredicateRestriction::Mode;

struct Gen {
  explicit Gen(std::uint64_t seed) : rng(seed) {}
  long integer(long lo, long hi) {
    return lo + static_cast<long>(rng.index(static_cast<std::size_t>(hi - lo + 1)));
  }
  bool chance(double p) { return rng.uniform() < p; }
  Rng rng;
};

std::shared_ptr<const Domain> random_domain(Gen& g) {
  std::vector<Component> cs;
  const long n = g.chance(0.15) ? 1 : 2;
  for (long k = 0; k < n; ++k) {
    const std::string name = "c" + std::to_string(k);
    if (g.chance(0.4)) {
      cs.push_back(g.chance(0.5) ? Component{name, 0, 360, true}
                                 : Component{name, -180, 180, true});
    } else {
      const double lo = static_cast<double>(g.integer(-5, 5));
      cs.push_back({name, lo, lo + std::ldexp(1.0, static_cast<int>(g.integer(2, 4))), false});
    }
  }
  return std::make_shared<const Domain>(std::move(cs));
}

// min + width * k / n.
double grid(const Component& c, long k, int n) {
  return c.min + c.width() * static_cast<double>(k) / n;
}

Box random_proposal(Gen& g, const Domain& d) {
  Box b;
  for (const Component& c : d.components()) {
    const double r = g.chance(0.15) ? 0 : 1;
    if (r == 0) {
      b.push_back({c.min, c.max});
    } else if (!c.circular) {
      const long x = g.integer(0, 16), y = g.chance(0.1) ? x : g.integer(0, 16);
      b.push_back({grid(c, std::min(x, y), 16), grid(c, std::max(x, y), 16)});
    } else {
      const long lo = g.integer(0, 15), w = g.chance(0.1) ? 0 : g.integer(1, 15);
      const long hi = lo + w > 16 ? lo + w - 16 : lo + w;  // the seam as max, as stored
      b.push_back({grid(c, lo, 16), grid(c, hi, 16)});
    }
  }
  return b;
}

// Named bounds of the restriction number `r` on the odd points (2r + 1) + 16m of the 1/64 grid:
// no two restrictions share a bound, so no lower-dimensional part is left on a restriction's
// boundary (where the two routes differ by design: Table 1 removes a point [3, 3] hit by
// [3, 5], the predicate's closed set keeps it). Linear bounds may reach past the domain, arcs
// may pass through the seam.
std::vector<std::pair<std::string, Interval>> random_bounds(Gen& g, const Domain& d, bool keep,
                                                            long r) {
  std::vector<std::pair<std::string, Interval>> out;
  const long residue = 2 * (r % 8) + 1;
  for (const Component& c : d.components()) {
    if (!g.chance(0.75)) continue;
    const long len = 16 * (keep ? g.integer(1, 3) : g.integer(1, 2));  // in 64ths
    if (!c.circular) {
      const long lo = 16 * g.integer(-1, 3) + residue;
      out.push_back({c.name, {grid(c, lo, 64), grid(c, lo + len, 64)}});
    } else {
      const long lo = 16 * g.integer(0, 3) + residue;
      long hi = lo + len;
      if (hi >= 64) hi -= 64;
      out.push_back({c.name, {grid(c, lo, 64), grid(c, hi, 64)}});
    }
  }
  if (out.empty()) {
    const Component& c = d[0];
    out.push_back({c.name, {grid(c, 16 + residue, 64), grid(c, 32 + residue, 64)}});
  }
  return out;
}

std::string number(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

// The box restriction's box as a predicate string (its keep set: R to forbid, F to keep).
std::string predicate(const Domain& d, const Box& b) {
  std::string out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    const Interval& v = b[i];
    if (v == Interval{c.min, c.max}) continue;  // unrestricted (a whole circle, a whole range)
    std::string term = c.name + " >= " + number(v.lo) + " && " + c.name + " <= " + number(v.hi);
    if (c.circular && v.lo > v.hi)
      term = "(" + c.name + " >= " + number(v.lo) + " || " + c.name + " <= " + number(v.hi) + ")";
    out += (out.empty() ? "" : " && ") + term;
  }
  return out;
}

RestrictionPtr twin(const std::shared_ptr<const Domain>& d, const BoxRestriction& r) {
  return PredicateRestriction::from_expression(
      d, predicate(*d, r.box()), r.mode() == BMode::keep ? PMode::keep : PMode::forbid);
}

std::vector<Box> hulls(const RegionPtr& r) {
  std::vector<Box> out;
  for (const RegionPtr& p : r->pieces())
    out.push_back(p->hull());
  return out;
}

std::string describe(const Box& b) {
  std::string s;
  for (const Interval& v : b)
    s += "[" + number(v.lo) + ", " + number(v.hi) + "]";
  return s;
}

// A point on the 1/128 grid (on every bound, seam and edge, and between them).
Point random_point(Gen& g, const Domain& d) {
  Point p;
  for (const Component& c : d.components())
    p.push_back(grid(c, g.integer(0, c.circular ? 127 : 128), 128));
  return p;
}

TEST(NonlinearCrossPath, RegionsPiecesAndMeasureAgree) {
  int compared = 0, paved = 0, split = 0, thin = 0;
  for (std::uint64_t seed = 1; seed <= 600; ++seed) {
    Gen g(seed * 7727);
    const auto dp = random_domain(g);
    const Domain& d = *dp;
    const Box proposal = random_proposal(g, d);
    std::vector<std::shared_ptr<BoxRestriction>> boxes;
    std::vector<RestrictionPtr> predicates;
    const long nr = g.integer(1, 3);
    for (long r = 0; r < nr; ++r) {
      const bool keep = g.chance(0.3);
      boxes.push_back(BoxRestriction::from_bounds(dp, random_bounds(g, d, keep, r),
                                                  keep ? BMode::keep : BMode::forbid));
      predicates.push_back(twin(dp, *boxes.back()));
    }
    RegionPtr a = std::make_shared<BoxRegion>(dp, proposal);
    RegionPtr b = a;
    for (std::size_t r = 0; r < boxes.size(); ++r) {
      a = boxes[r]->apply(a);
      b = predicates[r]->apply(b);
    }
    std::ostringstream what;
    what << "seed " << seed << " proposal " << describe(proposal);
    for (std::size_t r = 0; r < boxes.size(); ++r)
      what << "\n  " << (boxes[r]->mode() == BMode::keep ? "keep " : "forbid ")
           << predicate(d, boxes[r]->box());
    SCOPED_TRACE(what.str());
    ++compared;
    if (b->kind() == "paved") ++paved;
    EXPECT_EQ(b->undecided(), 0u);
    ASSERT_EQ(a->empty(), b->empty());
    const std::vector<Box> ha = hulls(a), hb = hulls(b);
    EXPECT_EQ(ha, hb);
    if (ha.size() > 1) ++split;
    if (!a->empty() && a->measure() == 0) ++thin;
    EXPECT_NEAR(a->measure(), b->measure(), 1e-9 * std::max(1.0, a->measure()));
    for (int k = 0; k < 60; ++k) {
      const Point p = random_point(g, d);
      ASSERT_EQ(a->contains(p), b->contains(p)) << "at " << p[0];
      for (std::size_t r = 0; r < boxes.size(); ++r)
        ASSERT_EQ(boxes[r]->admits(p), predicates[r]->admits(p)) << "restriction " << r;
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(paved, 250);  // the others: a restriction proved to hold on the whole hull
  EXPECT_GT(split, 40);
  EXPECT_GT(thin, 5);
  std::cout << compared << " scenarios, " << paved << " paved regions, " << split << " split, "
            << thin << " lower-dimensional\n";
}

TEST(NonlinearCrossPath, DecisionsAgree) {
  const char* deterministic[] = {"median", "closest-current", "proposer"};
  const SplitPolicy splits[] = {SplitPolicy::pieces, SplitPolicy::whole, SplitPolicy::best_piece};
  const Measure measures[] = {Measure::hausdorff, Measure::dissemblance, Measure::median};
  int decided = 0, locked = 0, paved_winners = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    Gen g(seed * 6007 + 3);
    const auto dp = random_domain(g);
    const Domain& d = *dp;
    std::vector<Behavior> box_path, nonlinear_path;
    std::vector<RestrictionPtr> all;
    long rank = 0;
    const long nb = g.integer(1, 4);
    for (long k = 0; k < nb; ++k) {
      Behavior bb{"b" + std::to_string(k), {}, {}};
      if (g.chance(0.9)) {
        Alternative alt{random_proposal(g, d), {}};
        alt.indifferent.assign(d.size(), false);
        for (std::size_t i = 0; i < d.size(); ++i)
          if (g.chance(0.2)) {
            alt.box[i] = {d[i].min, d[i].max};
            alt.indifferent[i] = true;
          }
        bb.proposals.push_back(alt);
      }
      Behavior nb_ = bb;
      const long nr = g.integer(0, 2);
      for (long r = 0; r < nr; ++r) {
        const bool keep = g.chance(0.25);
        auto box = BoxRestriction::from_bounds(dp, random_bounds(g, d, keep, rank++),
                                               keep ? BMode::keep : BMode::forbid);
        bb.restrictions.push_back(box);
        nb_.restrictions.push_back(twin(dp, *box));
        all.push_back(box);
        all.push_back(nb_.restrictions.back());
      }
      box_path.push_back(std::move(bb));
      nonlinear_path.push_back(std::move(nb_));
    }
    Options o;
    const std::string method = deterministic[g.integer(0, 2)];
    o.select.method = intervote::core_registry().make_selector(method);
    o.split = splits[g.integer(0, 2)];
    o.preference.measure = measures[g.integer(0, 2)];
    o.vote.tiebreak = g.chance(0.5) ? TieBreak::first : TieBreak::random;
    o.vote.seed = seed;
    const Point current = random_point(g, d);
    const ActionSelector selector(dp, o);
    const Decision da = selector.decide(box_path, current);
    const Decision db = selector.decide(nonlinear_path, current);
    SCOPED_TRACE("decision seed " + std::to_string(seed) + " selector " + method);
    ASSERT_EQ(da.agenda.size(), db.agenda.size());
    for (std::size_t i = 0; i < da.agenda.size(); ++i) {
      EXPECT_EQ(da.agenda[i].behavior, db.agenda[i].behavior);
      EXPECT_EQ(da.agenda[i].hull, db.agenda[i].hull) << "agenda item " << i;
    }
    EXPECT_EQ(da.scores, db.scores);
    EXPECT_EQ(db.undecided, 0u);
    ASSERT_EQ(da.winner, db.winner);
    if (!da.winner) {
      ++locked;
      continue;
    }
    ++decided;
    ASSERT_TRUE(da.action && db.action);
    const Region& wb = *db.agenda[*db.winner].region;
    if (wb.kind() == "paved") ++paved_winners;
    EXPECT_TRUE(wb.contains(*db.action));
    EXPECT_TRUE(da.agenda[*da.winner].region->contains(*db.action));
    for (const RestrictionPtr& r : all)
      EXPECT_TRUE(r->admits(*db.action)) << r->kind();
    EXPECT_EQ(*da.action, *db.action);
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(decided, 150);
  EXPECT_GT(paved_winners, 80);
  std::cout << decided << " decisions, " << locked << " locked, " << paved_winners
            << " won by paved regions\n";
}

}  // namespace
