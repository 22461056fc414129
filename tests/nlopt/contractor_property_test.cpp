// Properties of HC4Revise over the expression tree: soundness against point evaluation for
// random formulas (set and complement, plain ranges and boxes through the seam), and exactness
// on box-equivalent predicates. Hand-computed contractions are in contractor_test.cpp.

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "expression_tree.hpp"
#include "formula_support.hpp"
#include "nlopt_support.hpp"
#include "projections.hpp"

namespace {

using intervote::Box;
using intervote::Point;
namespace detail = intervote::nlopt::detail;
using detail::Side;
using R = detail::Interval;  // a plain range
using Ranges = detail::Ranges;

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- Soundness: no sampled point of the set (or of the complement) is removed.

// Whether x lies in the contracted plain ranges, or within a few ulps of them (a point that
// holds in double may lie outside the exact set by the rounding of its evaluation).
bool within(std::span<const R> box, const Point& x, double& worst) {
  bool in = true;
  for (std::size_t i = 0; i < box.size(); ++i) {
    if (detail::contains(box[i], x[i])) continue;
    const double gap =
        detail::is_empty(box[i]) ? kInf : std::max(box[i].lower() - x[i], x[i] - box[i].upper());
    worst = std::max(worst, gap / (1 + std::fabs(x[i])));
    in = in && gap <= 1e-12 * (1 + std::fabs(x[i]));
  }
  return in;
}

struct Soundness {
  long cases = 0, points = 0, in_set = 0, in_complement = 0, contracted = 0, lost = 0;
  double worst = 0;
};

// Contracts random boxes with `text` on both sides and checks ~1000 sampled points each.
void check_soundness(const intervote::Domain& d, const std::string& text, intervote::Rng& rng,
                     Soundness& s, int boxes = 4, int points = 1000) {
  const detail::Tree t = detail::parse(d, text, "f");
  for (int k = 0; k < boxes; ++k) {
    // A box of plain ranges (no arc through the seam).
    Ranges box;
    for (std::size_t i = 0; i < d.size(); ++i) {
      const double a = rng.uniform(d[i].min, d[i].max), b = rng.uniform(d[i].min, d[i].max);
      box.push_back(R(std::min(a, b), std::max(a, b)));
    }
    if (k == 0)
      for (std::size_t i = 0; i < d.size(); ++i)
        box[i] = R(d[i].min, d[i].max);
    // One pass, or to the fixpoint on every other box.
    auto run = [&](Ranges& r, Side side) {
      const std::span<R> span(r.data(), r.size());
      return k % 2 == 0 ? detail::contract(t, span, side)
                        : detail::contract_fixpoint(t, span, side);
    };
    Ranges set = box, complement = box;
    const bool set_left = run(set, Side::set);
    const bool complement_left = run(complement, Side::complement);
    for (std::size_t i = 0; i < d.size(); ++i)
      if (!set_left || !complement_left || set[i].lower() != box[i].lower() ||
          set[i].upper() != box[i].upper() || complement[i].lower() != box[i].lower() ||
          complement[i].upper() != box[i].upper())
        s.contracted += 1;
    ++s.cases;
    for (int j = 0; j < points; ++j) {
      Point x(d.size());
      for (std::size_t i = 0; i < d.size(); ++i) {
        // Corners first, then uniform.
        const double u = j < (1 << d.size()) ? ((j >> i) & 1) : rng.uniform();
        x[i] = box[i].lower() + u * (box[i].upper() - box[i].lower());
      }
      // Half of the points: in one side's contracted box but for one component, which lies
      // just outside it (within 1e-6 of the box's width), where a lost point would be.
      const Ranges& near = rng.uniform() < 0.5 ? set : complement;
      if (j >= points / 2 && !detail::is_empty(near[0])) {
        for (std::size_t i = 0; i < d.size(); ++i)
          x[i] = rng.uniform(near[i].lower(), near[i].upper());
        const std::size_t i = rng.index(d.size());
        const double w = 1e-6 * (box[i].upper() - box[i].lower()) * rng.uniform();
        if (rng.uniform() < 0.5 && near[i].lower() > box[i].lower())
          x[i] = std::max(box[i].lower(), near[i].lower() - w);
        else if (near[i].upper() < box[i].upper())
          x[i] = std::min(box[i].upper(), near[i].upper() + w);
      }
      for (std::size_t i = 0; i < d.size(); ++i)  // representatives stay below max
        if (d[i].circular && x[i] >= d[i].max) x[i] = std::nextafter(d[i].max, d[i].min);
      ++s.points;
      const detail::Truth h = detail::holds(t, x);
      if (h == detail::Truth::undefined) continue;
      const bool yes = h == detail::Truth::yes;
      (yes ? s.in_set : s.in_complement) += 1;
      Ranges& kept = yes ? set : complement;
      if (!within(std::span<const R>(kept.data(), kept.size()), x, s.worst)) {
        if (s.lost++ < 5)
          ADD_FAILURE() << text << ": " << (yes ? "set" : "complement") << " point (" << x[0]
                        << ", " << x[1] << (x.size() > 2 ? ", " + std::to_string(x[2]) : "")
                        << ") removed";
      }
    }
  }
}

TEST(Contractor, SoundOnRandomFormulas) {
  const auto d = nltest::xyz();
  intervote::Rng rng(21);
  nltest::FormulaOptions o;
  o.negation = true;
  nltest::FormulaGenerator gen(rng, o);
  Soundness s;
  for (int k = 0; k < 600; ++k)
    check_soundness(*d, gen.predicate(3), rng, s);
  EXPECT_EQ(s.lost, 0);
  // The test bites: both sides are sampled and boxes do get contracted.
  EXPECT_GT(s.in_set, s.points / 10);
  EXPECT_GT(s.in_complement, s.points / 10);
  EXPECT_GT(s.contracted, s.cases / 2);
  std::printf(
      "%ld cases, %ld points (%ld in the set, %ld in the complement), %ld contracted, "
      "worst relative gap of a kept point %g\n",
      s.cases, s.points, s.in_set, s.in_complement, s.contracted, s.worst);
}

TEST(Contractor, SoundOnRandomAngdiffFormulas) {
  const auto d = nltest::speed_heading();
  intervote::Rng rng(22);
  nltest::FormulaOptions o;
  o.variables = {"speed", "heading", "angdiff(heading, speed * 10)", "angdiff(heading, 90)",
                 "abs(angdiff(heading, 350))"};
  o.negation = true;
  o.lo = -200;
  o.hi = 200;
  nltest::FormulaGenerator gen(rng, o);
  Soundness s;
  for (int k = 0; k < 300; ++k)
    check_soundness(*d, gen.predicate(2), rng, s);
  EXPECT_EQ(s.lost, 0);
  EXPECT_GT(s.in_set, s.points / 10);
  EXPECT_GT(s.in_complement, s.points / 10);
}

// Boxes of the domain, arcs through the seam included: contract() and contract_parts() keep
// every sampled point of the set (and of the complement).
TEST(Contractor, SoundOnBoxesThroughTheSeam) {
  const auto d = nltest::speed_heading();
  intervote::Rng rng(23);
  nltest::FormulaOptions o;
  o.variables = {"speed",
                 "heading",
                 "angdiff(heading, speed * 10)",
                 "angdiff(heading, 90)",
                 "abs(angdiff(heading, 350))",
                 "sin(heading * _pi / 180)"};
  o.negation = true;
  o.lo = -200;
  o.hi = 200;
  nltest::FormulaGenerator gen(rng, o);
  long points = 0, kept = 0, seam = 0;
  for (int k = 0; k < 400; ++k) {
    const std::string text = gen.predicate(2);
    const detail::Tree t = detail::parse(*d, text, "f");
    for (int j = 0; j < 4; ++j) {
      const Box b = nltest::random_box(*d, rng);
      seam += b[1].lo > b[1].hi || b[1].hi == 360;
      for (Side side : {Side::set, Side::complement}) {
        Box c = b;
        const bool left = detail::contract(t, c, side);
        intervote::BoxList parts;
        const bool parts_left = detail::contract_parts(t, b, side, parts);
        EXPECT_EQ(left, parts_left) << text;
        for (int n = 0; n < 500; ++n) {
          const Point x = nltest::sample(*d, b, rng, n);
          const detail::Truth h = detail::holds(t, x);
          if (h == detail::Truth::undefined || (h == detail::Truth::yes) != (side == Side::set))
            continue;
          ++points;
          const bool in = left && intervote::contains(*d, c, x);
          const bool in_parts = parts_left && intervote::contains(*d, intervote::as_span(parts), x);
          kept += in && in_parts;
          if (!in || !in_parts) {
            ADD_FAILURE() << text << (side == Side::set ? " set" : " complement") << " point ("
                          << x[0] << ", " << x[1] << ") of [" << b[1].lo << ", " << b[1].hi
                          << "] removed: contracted to [" << c[1].lo << ", " << c[1].hi << "]";
            return;
          }
        }
      }
    }
  }
  EXPECT_EQ(kept, points);
  EXPECT_GT(points, 100000);
  EXPECT_GT(seam, 100);
}

TEST(Contractor, PartsOnBothSidesOfTheSeamStaySeparate) {
  const auto d = nltest::speed_heading();
  const detail::Tree t = detail::parse(*d, "abs(angdiff(heading, 0)) < 10", "f");
  intervote::BoxList parts;
  ASSERT_TRUE(detail::contract_parts(t, nltest::box({{0, 20}, {300, 20}}), Side::set, parts));
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0][1], (intervote::Interval{350, 360}));
  EXPECT_EQ(parts[1][1], (intervote::Interval{0, 10}));
  EXPECT_EQ(parts[0][0], (intervote::Interval{0, 20}));
  intervote::BoxList none;
  EXPECT_FALSE(detail::contract_parts(t, nltest::box({{0, 20}, {20, 340}}), Side::set, none));
  EXPECT_TRUE(none.empty());
}

// ---- Exactness: bounds on single components contract as the box algebra does.
//
// A predicate reads a circular component at its representative in [min, max): on a box, an arc
// through the seam is two ranges of representatives, [350, 10] is [350, 360] and [0, 10] (and
// [300, 360] is [300, 360] and the point 0). Over each range the atoms are intervals of the
// line [min, max], so the expected answer is the box algebra over the components taken as
// linear, range by range, joined again as the smallest sub-arc of the box holding them.

struct Formula {
  std::string text;
  // The expected contraction of a box of plain ranges: an atom intersects, && applies both
  // sides in turn, || takes the hull; empty as an empty Box.
  std::function<Box(const Box&)> expected;
};

Formula atom(const intervote::Domain& lin, intervote::Rng& rng, nltest::FormulaGenerator& gen) {
  const std::size_t i = rng.index(lin.size());
  const intervote::Component& c = lin[i];
  // Constants inside the component mostly, sometimes at or past its ends.
  const double u = rng.uniform(-0.1, 1.1);
  const double k =
      rng.uniform() < 0.1 ? (rng.uniform() < 0.5 ? c.min : c.max) : c.min + u * c.width();
  const bool upper = rng.uniform() < 0.5;  // component <= k, or >= k
  static const char* const kLe[] = {" <= ", " < "};
  static const char* const kGe[] = {" >= ", " > "};
  const std::string ks = gen.exact(k);
  std::string text;
  switch (rng.index(3)) {
    case 0:
      text = c.name + (upper ? kLe : kGe)[rng.index(2)] + ks;
      break;
    case 1:
      text = ks + (upper ? kGe : kLe)[rng.index(2)] + c.name;
      break;
    default:
      text = "!(" + c.name + (upper ? kGe : kLe)[rng.index(2)] + ks + ")";
  }
  auto expected = [lin, i, k, upper](const Box& b) -> Box {
    if (b.empty()) return b;
    const intervote::Component& cc = lin[i];
    Box bound = intervote::whole(lin);
    if (upper) {
      if (k < cc.min) return {};
      bound[i] = {cc.min, std::min(k, cc.max)};
    } else {
      if (k > cc.max) return {};
      bound[i] = {std::max(k, cc.min), cc.max};
    }
    intervote::BoxList out;
    intervote::intersect(lin, b, bound, out);
    if (out.empty()) return {};
    return intervote::hull(lin, out);
  };
  return {text, expected};
}

Formula box_formula(const intervote::Domain& lin, intervote::Rng& rng,
                    nltest::FormulaGenerator& gen, int depth) {
  if (depth <= 0 || rng.uniform() < 0.3) return atom(lin, rng, gen);
  const Formula a = box_formula(lin, rng, gen, depth - 1);
  const Formula b = box_formula(lin, rng, gen, depth - 1);
  if (rng.uniform() < 0.5)
    return {"(" + a.text + " && " + b.text + ")",
            [a, b](const Box& x) { return b.expected(a.expected(x)); }};
  return {"(" + a.text + " || " + b.text + ")", [a, b, lin](const Box& x) -> Box {
            const Box l = a.expected(x), r = b.expected(x);
            if (l.empty()) return r;
            if (r.empty()) return l;
            intervote::BoxList both{l, r};
            return intervote::hull(lin, both);
          }};
}

// The expected answer on a box of the domain, range by range.
Box expected_on(const intervote::Domain& d, const Formula& f, const Box& b) {
  std::vector<std::vector<intervote::Interval>> ranges(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const intervote::Component& c = d[i];
    const intervote::Interval& v = b[i];
    if (!c.circular || v == intervote::whole(c) || (v.lo <= v.hi && v.hi < c.max))
      ranges[i] = {v};
    else
      ranges[i] = {{v.lo, c.max}, {c.min, v.lo <= v.hi ? c.min : v.hi}};
  }
  std::vector<std::vector<intervote::Interval>> kept(d.size());
  std::vector<std::size_t> pick(d.size(), 0);
  for (;;) {
    Box part(d.size());
    for (std::size_t i = 0; i < d.size(); ++i)
      part[i] = ranges[i][pick[i]];
    const Box r = f.expected(part);
    if (!r.empty())
      for (std::size_t i = 0; i < d.size(); ++i) {
        intervote::Interval v = r[i];
        if (d[i].circular && v.lo == d[i].max) v = {d[i].min, d[i].min};
        kept[i].push_back(v);
      }
    std::size_t i = 0;
    while (i < d.size() && ++pick[i] == ranges[i].size())
      pick[i++] = 0;
    if (i == d.size()) break;
  }
  if (kept[0].empty()) return {};
  // Joined as the smallest sub-arc of the box's arc holding them (a contraction is a sub-box;
  // the circle's hull of [140, 206] and [0, 106] would be [0, 206], which leaves [140, 106]).
  Box out(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const intervote::Component& c = d[i];
    const intervote::Interval& p = b[i];
    auto off = [&](double v) { return v >= p.lo ? v - p.lo : v - p.lo + c.width(); };
    intervote::Interval r = kept[i][0];
    for (const intervote::Interval& v : kept[i]) {
      if (ranges[i].size() == 1) {
        r = {std::min(r.lo, v.lo), std::max(r.hi, v.hi)};
        continue;
      }
      if (off(v.lo) < off(r.lo)) r.lo = v.lo;
      if (off(v.hi) > off(r.hi)) r.hi = v.hi;
    }
    if (r.lo > r.hi && r.hi == c.min) r.hi = c.max;
    out[i] = r;
  }
  return out;
}

void check_exact(const std::shared_ptr<const intervote::Domain>& d, std::uint64_t seed) {
  std::vector<intervote::Component> linear = d->components();
  for (intervote::Component& c : linear)
    c.circular = false;
  const intervote::Domain lin(linear);
  intervote::Rng rng(seed);
  nltest::FormulaGenerator gen(rng);
  int checked = 0, emptied = 0;
  for (int k = 0; k < 1000; ++k) {
    const Formula f = box_formula(lin, rng, gen, 3);
    const detail::Tree t = detail::parse(*d, f.text, "f");
    Box b = k % 5 == 0 ? intervote::whole(*d) : nltest::random_box(*d, rng);
    const Box want = expected_on(*d, f, b);
    const Box before = b;
    const bool left = detail::contract(t, b);
    ++checked;
    if (want.empty()) {
      ++emptied;
      EXPECT_FALSE(left) << f.text;
      continue;
    }
    ASSERT_TRUE(left) << f.text;
    for (std::size_t i = 0; i < d->size(); ++i)
      EXPECT_EQ(b[i], want[i]) << f.text << " component " << i << " of [" << before[i].lo << ", "
                               << before[i].hi << "]: got [" << b[i].lo << ", " << b[i].hi
                               << "], box algebra [" << want[i].lo << ", " << want[i].hi << "]";
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_EQ(checked, 1000);
  EXPECT_GT(emptied, 0);
  EXPECT_LT(emptied, checked / 2);
}

TEST(Contractor, BoxEquivalentPredicatesAreExactLinear) {
  check_exact(nltest::xyz(), 31);
  check_exact(nltest::xy(0, 10), 32);
}

TEST(Contractor, BoxEquivalentPredicatesAreExactCircular) {
  check_exact(nltest::speed_heading(), 33);
  check_exact(std::make_shared<const intervote::Domain>(std::vector<intervote::Component>{
                  {"a", 0, 360, true}, {"b", -1, 1, false}, {"c", -180, 180, true}}),
              34);
}

}  // namespace
