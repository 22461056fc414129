// The cross-path property through the nonlinear route: random box-only scenarios decide the
// same through the box path (BoxRestriction) and the nonlinear path (the same boxes written as
// predicate strings, PredicateRestriction, the core's paving driven by the predicates'
// separators): the same pieces (hulls equal, exactly), the same measure, the same sets point by
// point, and the same decision (agenda hulls, scores, winner, action), bit for bit.
//
// Why exactly: a predicate whose atoms bound single components is contracted to the box
// algebra's bounds (selected, never computed), its disjunctions kept apart, and the paving cuts
// what the separator proves with the box algebra itself. Bounds are arbitrary doubles (not on
// any grid of the paving), in two and three components, linear and circular, kept and
// forbidden. Two restrictions never share a bound (where the routes differ by design on a
// lower-dimensional part: Table 1 removes a point [3, 3] hit by [3, 5], the predicate's closed
// set keeps it).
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
  const long n = g.chance(0.1) ? 1 : g.chance(0.6) ? 2 : 3;
  for (long k = 0; k < n; ++k) {
    const std::string name = "c" + std::to_string(k);
    if (g.chance(0.4)) {
      cs.push_back(g.chance(0.5) ? Component{name, 0, 360, true}
                                 : Component{name, -180, 180, true});
    } else {
      const double lo = static_cast<double>(g.integer(-5, 5));
      cs.push_back({name, lo, lo + static_cast<double>(g.integer(1, 20)) * 0.7, false});
    }
  }
  return std::make_shared<const Domain>(std::move(cs));
}

// A value of c's range [min, max) at a uniform fraction u (no grid: any double).
double at(const Component& c, double u) {
  const double x = c.min + c.width() * u;
  return c.circular && x >= c.max ? c.min : x;
}

Box random_proposal(Gen& g, const Domain& d) {
  Box b;
  for (const Component& c : d.components()) {
    if (g.chance(0.15)) {
      b.push_back({c.min, c.max});
      continue;
    }
    const double x = at(c, g.rng.uniform()), y = g.chance(0.1) ? x : at(c, g.rng.uniform());
    if (!c.circular) {
      b.push_back({std::min(x, y), std::max(x, y)});
    } else {
      b.push_back({x, y});  // an arc from x to y, through the seam when y < x
    }
  }
  return b;
}

// Named bounds of one restriction: arbitrary doubles, reaching past the domain at times (a
// linear bound), through the seam at times (an arc).
std::vector<std::pair<std::string, Interval>> random_bounds(Gen& g, const Domain& d, bool keep) {
  std::vector<std::pair<std::string, Interval>> out;
  for (const Component& c : d.components()) {
    if (!g.chance(0.7)) continue;
    const double len = (keep ? 0.2 + 0.6 * g.rng.uniform() : 0.05 + 0.4 * g.rng.uniform());
    if (!c.circular) {
      const double lo = c.min + c.width() * (1.2 * g.rng.uniform() - 0.1);
      out.push_back({c.name, {lo, lo + len * c.width()}});
    } else {
      const double lo = at(c, g.rng.uniform());
      double hi = lo + len * c.width();
      if (hi >= c.max) hi -= c.width();
      out.push_back({c.name, {lo, hi}});
    }
  }
  if (out.empty()) {
    const Component& c = d[0];
    out.push_back({c.name, {at(c, 0.3 * g.rng.uniform()), at(c, 0.5 + 0.4 * g.rng.uniform())}});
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

// A point anywhere, or on a bound of one of the boxes (where the two routes must agree too).
Point random_point(Gen& g, const Domain& d, const std::vector<Box>& boxes) {
  Point p;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    double x = at(c, g.rng.uniform());
    if (!boxes.empty() && g.chance(0.3)) {
      const Interval& v = boxes[g.rng.index(boxes.size())][i];
      x = g.chance(0.5) ? v.lo : v.hi;
    }
    if (!c.circular) x = std::clamp(x, c.min, c.max);
    p.push_back(wrap(c, x));
  }
  return p;
}

TEST(NonlinearCrossPath, RegionsPiecesAndMeasureAgree) {
  int compared = 0, paved = 0, split = 0, thin = 0;
  for (std::uint64_t seed = 1; seed <= 1200; ++seed) {
    Gen g(seed * 7727);
    const auto dp = random_domain(g);
    const Domain& d = *dp;
    const Box proposal = random_proposal(g, d);
    std::vector<std::shared_ptr<BoxRestriction>> boxes;
    std::vector<RestrictionPtr> predicates;
    const long nr = g.integer(1, 3);
    for (long r = 0; r < nr; ++r) {
      const bool keep = g.chance(0.3);
      boxes.push_back(BoxRestriction::from_bounds(dp, random_bounds(g, d, keep),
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
    std::vector<Box> bounds{proposal};
    for (const auto& r : boxes)
      bounds.push_back(r->box());
    for (int k = 0; k < 60; ++k) {
      const Point p = random_point(g, d, bounds);
      ASSERT_EQ(a->contains(p), b->contains(p)) << "at " << p[0];
      for (std::size_t r = 0; r < boxes.size(); ++r)
        ASSERT_EQ(boxes[r]->admits(p), predicates[r]->admits(p)) << "restriction " << r;
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(paved, 500);  // the others: a restriction proved to hold on the whole hull
  EXPECT_GT(split, 100);
  EXPECT_GT(thin, 100);
  std::cout << compared << " scenarios, " << paved << " paved regions, " << split << " split, "
            << thin << " lower-dimensional\n";
}

TEST(NonlinearCrossPath, DecisionsAgree) {
  const char* deterministic[] = {"median", "closest-current", "proposer"};
  const SplitPolicy splits[] = {SplitPolicy::pieces, SplitPolicy::whole, SplitPolicy::best_piece};
  const Measure measures[] = {Measure::hausdorff, Measure::dissemblance, Measure::median};
  int decided = 0, locked = 0, paved_winners = 0;
  for (std::uint64_t seed = 1; seed <= 1200; ++seed) {
    Gen g(seed * 6007 + 3);
    const auto dp = random_domain(g);
    const Domain& d = *dp;
    std::vector<Behavior> box_path, nonlinear_path;
    std::vector<RestrictionPtr> all;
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
        auto box = BoxRestriction::from_bounds(dp, random_bounds(g, d, keep),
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
    const Point current = random_point(g, d, {});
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
  EXPECT_GT(decided, 900);
  EXPECT_GT(paved_winners, 600);
  std::cout << decided << " decisions, " << locked << " locked, " << paved_winners
            << " won by paved regions\n";
}

}  // namespace
