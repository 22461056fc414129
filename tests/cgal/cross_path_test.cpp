// The cross-path property: random box-only scenarios decide the same through the box
// path (BoxRestriction) and the polygon path (the same boxes as PolygonRestriction rectangles,
// CGAL polygon sets): the same regions point by point, the same pieces (hulls equal, exactly),
// the same measure, and the same decision (agenda hulls, scores, winner, action).

#include <gtest/gtest.h>

#include <cmath>

#include "cgal_support.hpp"
#include "intervote/io/registry.hpp"
#include "intervote/pipeline/action_selector.hpp"

namespace {

using namespace ivcgal;
using intervote::ActionSelector;
using intervote::Alternative;
using intervote::Behavior;
using intervote::Options;
using intervote::RestrictionPtr;
using BMode = BoxRestriction::Mode;
using PMode = PolygonRestriction::Mode;

struct Case {
  std::shared_ptr<const Domain> domain;
  std::size_t i = 0, j = 1;  // the plane of the polygon path
  bool grid = true;
};

Case random_case(Gen& g) {
  Case c;
  std::vector<Component> cs;
  const long n = g.chance(0.75) ? 2 : 3;
  for (long k = 0; k < n; ++k) {
    std::string name = "c";
    name += static_cast<char>('0' + k);
    if (g.chance(0.45)) {
      cs.push_back(g.chance(0.5) ? Component{name, 0, 360, true}
                                 : Component{name, -180, 180, true});
    } else {
      const double lo = static_cast<double>(g.integer(-5, 5));
      cs.push_back({name, lo, lo + static_cast<double>(g.integer(2, 12)), false});
    }
  }
  c.domain = std::make_shared<const Domain>(std::move(cs));
  c.grid = g.chance(0.65);
  if (n == 3) {
    const long pick = g.integer(0, 2);
    c.i = pick == 2 ? 1 : 0;
    c.j = pick == 0 ? 1 : 2;
  }
  return c;
}

double value(Gen& g, bool grid, double lo, double hi) {
  if (!grid) return g.uni(lo, hi);
  // Grid values: integers, and the domain's own bounds.
  return static_cast<double>(
      g.integer(static_cast<long>(std::ceil(lo)), static_cast<long>(std::floor(hi))));
}

Box random_proposal(Gen& g, const Domain& d, bool grid) {
  Box b;
  for (const Component& c : d.components()) {
    const double r = g.u();
    if (r < 0.15) {
      b.push_back({c.min, c.max});
    } else if (!c.circular) {
      const double x = value(g, grid, c.min, c.max);
      const double y = r < 0.25 ? x : value(g, grid, c.min, c.max);
      b.push_back({std::min(x, y), std::max(x, y)});
    } else {
      double lo = value(g, grid, c.min, c.max);
      if (lo >= c.max) lo = c.min;
      const double w = r < 0.25 ? 0.0 : value(g, grid, 0, c.width() - 1);
      double hi = lo + w;
      if (hi > c.max) hi -= c.width();
      b.push_back({lo, hi});
    }
  }
  return b;
}

// Named bounds of a box restriction: reaching past the domain, arcs either way round. With
// `plane_only`, only the plane's components are named (so that it converts to a polygon).
std::vector<std::pair<std::string, Interval>> random_bounds(Gen& g, const Case& c, bool keep,
                                                            bool plane_only) {
  const Domain& d = *c.domain;
  std::vector<std::pair<std::string, Interval>> out;
  for (std::size_t k = 0; k < d.size(); ++k) {
    const Component& comp = d[k];
    const bool on_plane = k == c.i || k == c.j;
    if (plane_only && !on_plane) continue;
    if (!g.chance(on_plane ? 0.8 : 0.5)) continue;
    const double w = comp.width();
    const double shortest = keep ? 0.3 * w : 0.05 * w, longest = keep ? 1.1 * w : 0.6 * w;
    const double len = g.chance(0.06) ? 0.0 : std::round(g.uni(shortest, longest));
    if (!comp.circular) {
      const double x = value(g, c.grid, comp.min - w / 4, comp.max);
      out.push_back({comp.name, {x, x + (c.grid ? len : g.uni(shortest, longest))}});
    } else {
      const double a = value(g, c.grid, comp.min - w / 2, comp.max + w / 2);
      const double l = std::min(w, c.grid ? len : g.uni(shortest, longest));
      const bool seam_form = l > 0 && l < w && g.chance(0.5);
      out.push_back({comp.name, {a, seam_form ? a + l - w : a + l}});
    }
  }
  if (out.empty()) {
    const Component& comp = d[c.i];
    out.push_back({comp.name, {comp.min + comp.width() / 4, comp.min + comp.width() / 2}});
  }
  return out;
}

// An arc as polygon coordinates lo .. hi on an unrolled line: through the seam, hi + P or
// lo - P, whichever is exact in doubles (else the two paths would differ by a rounding).
bool unrolled(const Component& c, const Interval& v, double& lo, double& hi) {
  lo = v.lo;
  hi = v.hi;
  if (!c.circular || v.lo <= v.hi) return true;
  auto exact_sum = [](double a, double b, double& s) {
    s = a + b;
    const double bb = s - a;
    return (a - (s - bb)) + (b - bb) == 0;
  };
  if (exact_sum(v.hi, c.width(), hi)) return true;
  hi = v.hi;
  return exact_sum(v.lo, -c.width(), lo);
}

// The polygon-path twin of a box restriction, or the box restriction itself when it is not a
// rectangle of the plane (degenerate there, or naming another component). The rectangle is
// written with its vertices in a random order and direction, with extra collinear vertices.
RestrictionPtr twin(Gen& g, const Case& c, const std::shared_ptr<BoxRestriction>& r) {
  const Domain& d = *c.domain;
  const Box& b = r->box();
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (k == c.i || k == c.j) {
      if (b[k].degenerate()) return r;
    } else if (!(b[k] == Interval{d[k].min, d[k].max})) {
      return r;
    }
  }
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  if (!unrolled(d[c.i], b[c.i], x0, x1) || !unrolled(d[c.j], b[c.j], y0, y1)) return r;
  Ring ring;
  const std::array<std::array<double, 2>, 4> corners{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
  for (int k = 0; k < 4; ++k) {
    ring.push_back(corners[static_cast<std::size_t>(k)]);
    if (g.chance(0.3)) {
      const auto& n = corners[static_cast<std::size_t>((k + 1) % 4)];
      const auto& p = corners[static_cast<std::size_t>(k)];
      if (p[0] == n[0]) ring.push_back({p[0], (p[1] + n[1]) / 2});
      if (p[1] == n[1]) ring.push_back({(p[0] + n[0]) / 2, p[1]});
    }
  }
  std::rotate(ring.begin(), ring.begin() + g.integer(0, static_cast<long>(ring.size()) - 1),
              ring.end());
  if (g.chance(0.5)) std::reverse(ring.begin(), ring.end());
  // Give the components in either order.
  const bool swap = g.chance(0.5);
  if (swap)
    for (auto& v : ring)
      std::swap(v[0], v[1]);
  const std::array<std::string, 2> over =
      swap ? std::array<std::string, 2>{d[c.j].name, d[c.i].name}
           : std::array<std::string, 2>{d[c.i].name, d[c.j].name};
  const PMode mode = r->mode() == BMode::keep ? PMode::keep : PMode::forbid;
  // Half the twins as a union of one shape: always a CGAL polygon set, the other route.
  if (g.chance(0.5))
    return std::make_shared<PolygonRestriction>(
        c.domain, over, std::vector<PolygonRestriction::Shape>{{ring, {}}}, mode);
  return std::make_shared<PolygonRestriction>(c.domain, over, ring, std::vector<Ring>{}, mode);
}

std::vector<Box> hulls(const RegionPtr& r) {
  std::vector<Box> out;
  for (const RegionPtr& p : r->pieces())
    out.push_back(p->hull());
  return out;
}

Point random_point(Gen& g, const Domain& d, bool grid) {
  Point p;
  for (const Component& c : d.components()) {
    double x = value(g, grid, c.min, c.max);
    if (c.circular && x >= c.max) x = c.min;
    p.push_back(x);
  }
  return p;
}

Point point_in(Gen& g, const Domain& d, const Box& b, bool grid) {
  Point p;
  for (std::size_t k = 0; k < d.size(); ++k) {
    const Component& c = d[k];
    const double e = extent(c, b[k]);
    double x = b[k].lo + (grid ? std::round(g.uni(0, e)) : g.uni(0, e));
    if (g.chance(0.1)) x = b[k].lo + e;
    if (c.circular) x = on_circle(c, x);
    p.push_back(std::min(x, c.circular ? x : c.max));
  }
  return p;
}

TEST(CrossPath, RegionsPiecesAndMeasureAgree) {
  // Rectangles given as one polygon go the linear solver's route (a rectangle is the box it
  // is, one through the seam two boxes); given as a union of shapes they are CGAL polygon
  // sets: both must agree with the box path.
  int compared = 0, polygon_regions = 0, convex_route = 0, split = 0, thin = 0;
  for (std::uint64_t seed = 1; seed <= 1500; ++seed) {
    Gen g(seed * 104729);
    const Case c = random_case(g);
    const Domain& d = *c.domain;
    const Box proposal = random_proposal(g, d, c.grid);
    std::vector<std::shared_ptr<BoxRestriction>> boxes;
    std::vector<RestrictionPtr> polys;
    const long nr = g.integer(1, 4);
    for (long r = 0; r < nr; ++r) {
      const bool keep = g.chance(0.3);
      boxes.push_back(BoxRestriction::from_bounds(
          c.domain, random_bounds(g, c, keep, d.size() == 2 || g.chance(0.7)),
          keep ? BMode::keep : BMode::forbid));
      polys.push_back(twin(g, c, boxes.back()));
    }
    RegionPtr a = std::make_shared<BoxRegion>(c.domain, proposal);
    RegionPtr b = a;
    for (std::size_t r = 0; r < boxes.size(); ++r) {
      a = boxes[r]->apply(a);
      b = polys[r]->apply(b);
    }
    std::ostringstream what;
    what << "seed " << seed << " proposal " << describe(proposal) << " plane " << c.i << c.j;
    for (std::size_t r = 0; r < boxes.size(); ++r)
      what << "\n  " << (boxes[r]->mode() == BMode::keep ? "keep " : "forbid ")
           << describe(boxes[r]->box()) << " as " << polys[r]->kind();
    SCOPED_TRACE(what.str());
    ++compared;
    if (b->kind() == "polygon") ++polygon_regions;
    for (const RestrictionPtr& r : polys)
      if (const auto* pr = dynamic_cast<const PolygonRestriction*>(r.get()))
        if (pr->convex_parts()) ++convex_route;
    ASSERT_EQ(a->empty(), b->empty());
    const std::vector<Box> ha = hulls(a), hb = hulls(b);
    EXPECT_EQ(ha, hb);
    if (ha.size() > 1) ++split;
    if (!a->empty() && a->measure() == 0) ++thin;
    EXPECT_NEAR(a->measure(), b->measure(), 1e-9 * std::max(1.0, a->measure()));
    if (!a->empty()) {
      EXPECT_EQ(a->hull(), b->hull());
    }
    // The same closed set, point by point (grid points land on boundaries and seams).
    for (int k = 0; k < 40; ++k) {
      const Point p = k < 20 ? point_in(g, d, proposal, c.grid) : random_point(g, d, c.grid);
      ASSERT_EQ(a->contains(p), b->contains(p)) << "at " << describe(p);
      // On a linear component's domain edge a box restriction, like the regions, counts a
      // forbidden box reaching the edge as interior (the point is not admitted); a polygon's
      // admits() takes its edge there as boundary (admitted). Elsewhere they agree.
      bool edge = false;
      for (std::size_t q = 0; q < d.size(); ++q)
        edge = edge || (!d[q].circular && (p[q] == d[q].min || p[q] == d[q].max));
      for (std::size_t r = 0; r < boxes.size() && !edge; ++r)
        ASSERT_EQ(boxes[r]->admits(p), polys[r]->admits(p))
            << "restriction " << r << " at " << describe(p);
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(polygon_regions, 300);
  EXPECT_GT(convex_route, 800);
  EXPECT_GT(split, 100);
  EXPECT_GT(thin, 20);
  std::cout << compared << " scenarios, " << polygon_regions << " polygon regions, " << convex_route
            << " rectangles as convex parts, " << split << " split, " << thin
            << " lower-dimensional\n";
}

TEST(CrossPath, DecisionsAgree) {
  const char* deterministic[] = {"median", "closest-current", "proposer"};
  const intervote::SplitPolicy splits[] = {intervote::SplitPolicy::pieces,
                                           intervote::SplitPolicy::whole,
                                           intervote::SplitPolicy::best_piece};
  const intervote::Measure measures[] = {
      intervote::Measure::hausdorff, intervote::Measure::dissemblance, intervote::Measure::median};
  int decided = 0, same_action = 0, equidistant = 0, polygon_winners = 0;
  for (std::uint64_t seed = 1; seed <= 700; ++seed) {
    Gen g(seed * 7919 + 17);
    const Case c = random_case(g);
    const Domain& d = *c.domain;
    std::vector<Behavior> box_path, polygon_path;
    std::vector<RestrictionPtr> all;
    const long nb = g.integer(1, 4);
    for (long k = 0; k < nb; ++k) {
      Behavior bb{"b" + std::to_string(k), {}, {}};
      if (g.chance(0.9)) {
        Alternative alt{random_proposal(g, d, c.grid), {}};
        alt.indifferent.assign(d.size(), false);
        for (std::size_t i = 0; i < d.size(); ++i)
          if (g.chance(0.2)) {
            alt.box[i] = {d[i].min, d[i].max};
            alt.indifferent[i] = true;
          }
        bb.proposals.push_back(alt);
      }
      Behavior pb = bb;
      const long nr = g.integer(0, 3);
      for (long r = 0; r < nr; ++r) {
        const bool keep = g.chance(0.25);
        auto box = BoxRestriction::from_bounds(
            c.domain, random_bounds(g, c, keep, d.size() == 2 || g.chance(0.7)),
            keep ? BMode::keep : BMode::forbid);
        bb.restrictions.push_back(box);
        pb.restrictions.push_back(twin(g, c, box));
        all.push_back(box);
      }
      box_path.push_back(std::move(bb));
      polygon_path.push_back(std::move(pb));
    }
    Options o;
    const std::string method = deterministic[g.integer(0, 2)];
    o.select.method = intervote::core_registry().make_selector(method);
    o.split = splits[g.integer(0, 2)];
    o.preference.measure = measures[g.integer(0, 2)];
    o.vote.tiebreak = g.chance(0.5) ? intervote::TieBreak::first : intervote::TieBreak::random;
    o.vote.seed = seed;
    const Point current = random_point(g, d, c.grid);
    const ActionSelector selector(c.domain, o);
    const auto da = selector.decide(box_path, current);
    const auto db = selector.decide(polygon_path, current);
    SCOPED_TRACE("decision seed " + std::to_string(seed) + " selector " + method);
    ASSERT_EQ(da.agenda.size(), db.agenda.size());
    for (std::size_t i = 0; i < da.agenda.size(); ++i) {
      EXPECT_EQ(da.agenda[i].behavior, db.agenda[i].behavior);
      EXPECT_EQ(da.agenda[i].hull, db.agenda[i].hull) << "agenda item " << i;
      EXPECT_NEAR(da.agenda[i].region->measure(), db.agenda[i].region->measure(),
                  1e-9 * std::max(1.0, da.agenda[i].region->measure()));
    }
    EXPECT_EQ(da.scores, db.scores);
    ASSERT_EQ(da.winner, db.winner);
    EXPECT_EQ(da.vetoes.size(), db.vetoes.size());
    for (std::size_t v = 0; v < std::min(da.vetoes.size(), db.vetoes.size()); ++v)
      EXPECT_EQ(da.vetoes[v].removed, db.vetoes[v].removed);
    if (!da.winner) continue;
    ++decided;
    ASSERT_TRUE(da.action && db.action);
    const auto& wa = *da.agenda[*da.winner].region;
    const auto& wb = *db.agenda[*db.winner].region;
    if (wb.kind() == "polygon") ++polygon_winners;
    EXPECT_TRUE(wb.contains(*db.action));
    EXPECT_TRUE(wa.contains(*db.action));
    for (const auto& r : all)
      EXPECT_TRUE(r->admits(*db.action));
    if (*da.action == *db.action) {
      ++same_action;
    } else {
      // Two points of the region equally near the target (a tie the two paths break apart):
      // allowed, and counted; anything else is a failure.
      EXPECT_TRUE(wb.contains(*da.action));
      const Point target = method == "closest-current"
                               ? current
                               : intervote::midpoint(d, da.agenda[*da.winner].hull);
      if (method != "proposer") {
        EXPECT_NEAR(intervote::normalized_distance(d, *da.action, target),
                    intervote::normalized_distance(d, *db.action, target), 1e-12);
      }
      ++equidistant;
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(decided, 400);
  EXPECT_GT(polygon_winners, 100);
  EXPECT_GT(same_action, 20 * equidistant);
  std::cout << decided << " decisions, " << polygon_winners << " won by polygon regions, "
            << same_action << " same action, " << equidistant << " equidistant ties\n";
}

}  // namespace
