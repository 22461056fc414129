// HC4Revise over the expression tree: hand-computed contractions, soundness against point
// evaluation for random formulas (set and complement), and exactness on box-equivalent
// predicates.

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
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

Ranges ranges(std::initializer_list<std::pair<double, double>> v) {
  Ranges r;
  for (auto [lo, hi] : v)
    r.push_back(R(lo, hi));
  return r;
}

// Contracts plain ranges; empty result as an empty list.
Ranges contracted(const intervote::Domain& d, const std::string& text, Ranges box,
                  Side side = Side::set) {
  const detail::Tree t = detail::parse(d, text, "f");
  if (!detail::contract(t, std::span<R>(box.data(), box.size()), side)) return {};
  return box;
}

void expect_range(const R& r, double lo, double hi, double tol = 0) {
  EXPECT_NEAR(r.lower(), lo, tol);
  EXPECT_NEAR(r.upper(), hi, tol);
  EXPECT_LE(r.lower(), lo);  // sound: never inside the exact answer
  EXPECT_GE(r.upper(), hi);
}

TEST(Contractor, LinearSum) {
  const auto d = nltest::xy(0, 10);
  const Ranges r = contracted(*d, "x + y <= 4", ranges({{0, 10}, {0, 10}}));
  ASSERT_EQ(r.size(), 2u);
  expect_range(r[0], 0, 4);
  expect_range(r[1], 0, 4);
  // The complement x + y > 4 removes nothing from this box.
  const Ranges c = contracted(*d, "x + y <= 4", ranges({{0, 10}, {0, 10}}), Side::complement);
  expect_range(c[0], 0, 10);
  // ... but from [0, 1] x [0, 10] it cuts y below 3.
  const Ranges c2 = contracted(*d, "x + y <= 4", ranges({{0, 1}, {0, 10}}), Side::complement);
  expect_range(c2[1], 3, 10);
  EXPECT_TRUE(contracted(*d, "x + y <= 4", ranges({{5, 10}, {0, 10}})).empty());
}

TEST(Contractor, SquareAndRoots) {
  const auto d = nltest::xy(-10, 10);
  expect_range(contracted(*d, "x^2 <= 4", ranges({{-5, 5}, {0, 1}}))[0], -2, 2);
  expect_range(contracted(*d, "x^2 <= 4", ranges({{1, 5}, {0, 1}}))[0], 1, 2);
  // The complement x^2 >= 4 of [-1, 5] is [-1, 5] ∩ ((-inf, -2] ∪ [2, inf)) = [2, 5].
  expect_range(contracted(*d, "x^2 <= 4", ranges({{-1, 5}, {0, 1}}), Side::complement)[0], 2, 5);
  expect_range(contracted(*d, "x^3 >= 8", ranges({{-5, 5}, {0, 1}}))[0], 2, 5, 1e-12);
  expect_range(contracted(*d, "x^-1 >= 0.5", ranges({{-5, 5}, {0, 1}}))[0], 0, 2, 1e-12);
  expect_range(contracted(*d, "sqrt(x) >= 2", ranges({{-5, 10}, {0, 1}}))[0], 4, 10);
  // sqrt is undefined below 0: its complement sqrt(x) < 2 keeps [0, 4] only.
  expect_range(contracted(*d, "sqrt(x) >= 2", ranges({{-5, 10}, {0, 1}}), Side::complement)[0], 0,
               4);
  expect_range(contracted(*d, "x^0.5 <= 2", ranges({{-5, 10}, {0, 1}}))[0], 0, 4, 1e-12);
  expect_range(contracted(*d, "2^x <= 8", ranges({{-5, 10}, {0, 1}}))[0], -5, 3, 1e-12);
}

TEST(Contractor, ProductsAndQuotients) {
  const auto d = nltest::xy(-10, 10);
  // x * y >= 4 with y in [1, 2]: x >= 2.
  const Ranges r = contracted(*d, "x * y >= 4", ranges({{-10, 10}, {1, 2}}));
  expect_range(r[0], 2, 10);
  // x * y >= 4 with y in [-1, 2] (straddling 0): x <= -4 or x >= 2, hull [-10, 10]; on
  // x in [-3, 10] only x >= 2 is left.
  expect_range(contracted(*d, "x * y >= 4", ranges({{-3, 10}, {-1, 2}}))[0], 2, 10);
  // x / y <= 1 with x in [4, 5] and y in [-10, 10]: y >= 4 or y < 0.
  const Ranges q = contracted(*d, "x / y <= 1", ranges({{4, 5}, {1, 10}}));
  expect_range(q[1], 4, 10);
}

TEST(Contractor, ExpAndLogs) {
  const auto d = nltest::xy(-10, 10);
  expect_range(contracted(*d, "exp(x) <= 1", ranges({{-5, 5}, {0, 1}}))[0], -5, 0, 1e-14);
  expect_range(contracted(*d, "ln(x) >= 0", ranges({{-5, 5}, {0, 1}}))[0], 1, 5, 1e-14);
  expect_range(contracted(*d, "log10(x) <= 0", ranges({{-5, 5}, {0, 1}}))[0], 0, 1, 1e-14);
  expect_range(contracted(*d, "log2(x) >= 2", ranges({{-5, 5}, {0, 1}}))[0], 4, 5, 1e-13);
  EXPECT_TRUE(contracted(*d, "exp(x) < 0", ranges({{-5, 5}, {0, 1}})).empty());
}

TEST(Contractor, TanNearItsPoles) {
  const auto d = nltest::xy(-10, 10);
  const double h = std::numbers::pi / 2;
  // [1, 2] holds the pole pi/2: tan >= 10 just before it, tan <= -10 just after it.
  expect_range(contracted(*d, "tan(x) >= 10", ranges({{1, 2}, {0, 1}}))[0], std::atan(10.0), h,
               1e-12);
  expect_range(contracted(*d, "tan(x) <= -10", ranges({{1, 2}, {0, 1}}))[0], h,
               std::numbers::pi - std::atan(10.0), 1e-12);
  // |tan x| <= 1 on [0, 4]: [0, pi/4] ∪ [3pi/4, 5pi/4], hull [0, 5pi/4].
  expect_range(contracted(*d, "abs(tan(x)) <= 1", ranges({{0, 4}, {0, 1}}))[0], 0,
               5 * std::numbers::pi / 4, 1e-12);
  // On (pi/4, 3pi/4) every point has |tan| > 1 or is the pole: nothing left.
  EXPECT_TRUE(contracted(*d, "abs(tan(x)) <= 1", ranges({{0.8, 2.3}, {0, 1}})).empty());
}

TEST(Contractor, SinCosAndInverses) {
  const auto d = nltest::xy(-10, 10);
  const double pi = std::numbers::pi;
  expect_range(contracted(*d, "sin(x) >= 0.5", ranges({{0, 10}, {0, 1}}))[0], pi / 6,
               2 * pi + 5 * pi / 6, 1e-12);
  expect_range(contracted(*d, "cos(x) >= 0.5", ranges({{0.5, 5}, {0, 1}}))[0], 0.5, pi / 3, 1e-12);
  expect_range(contracted(*d, "asin(x) >= 0.5", ranges({{-5, 5}, {0, 1}}))[0], std::sin(0.5), 1,
               1e-12);
  expect_range(contracted(*d, "acos(x) >= 2", ranges({{-5, 5}, {0, 1}}))[0], -1, std::cos(2.0),
               1e-12);
  expect_range(contracted(*d, "atan(x) >= 1", ranges({{-5, 5}, {0, 1}}))[0], std::tan(1.0), 5,
               1e-12);
  expect_range(contracted(*d, "tanh(x) <= 0.5", ranges({{-5, 5}, {0, 1}}))[0], -5, std::atanh(0.5),
               1e-12);
  expect_range(contracted(*d, "cosh(x) <= 2", ranges({{-5, 5}, {0, 1}}))[0], -std::acosh(2.0),
               std::acosh(2.0), 1e-12);
}

TEST(Contractor, Atan2) {
  const auto d = nltest::xy(-10, 10);
  // Angles of at least 45 degrees from x in [1, 2]: y >= x >= 1.
  const Ranges r = contracted(*d, "atan2(y, x) >= _pi/4", ranges({{1, 2}, {-5, 5}}));
  expect_range(r[1], 1, 5, 1e-12);
  // Angles in [3, pi]: x <= 0 and 0 <= y <= |x| tan(pi - 3).
  const Ranges s = contracted(*d, "atan2(y, x) >= 3", ranges({{-2, 2}, {-1, 1}}));
  expect_range(s[0], -2, 0);
  expect_range(s[1], 0, 2 * std::tan(std::numbers::pi - 3), 1e-12);
  // Its complement (angles below 3) removes nothing.
  const Ranges c = contracted(*d, "atan2(y, x) >= 3", ranges({{-2, 2}, {-1, 1}}), Side::complement);
  expect_range(c[0], -2, 2);
}

TEST(Contractor, MinMaxAbsSignRint) {
  const auto d = nltest::xy(-10, 10);
  const Ranges m = contracted(*d, "min(x, y) >= 2", ranges({{0, 5}, {-3, 4}}));
  expect_range(m[0], 2, 5);
  expect_range(m[1], 2, 4);
  const Ranges n = contracted(*d, "max(x, y) <= 1", ranges({{0, 5}, {-3, 4}}));
  expect_range(n[0], 0, 1);
  expect_range(n[1], -3, 1);
  // max(x, y) >= 4 with x <= 3: y must be it.
  expect_range(contracted(*d, "max(x, y) >= 4", ranges({{0, 3}, {-3, 5}}))[1], 4, 5);
  expect_range(contracted(*d, "abs(x - 1) <= 2", ranges({{-5, 5}, {0, 1}}))[0], -1, 3);
  expect_range(contracted(*d, "sign(x) > 0", ranges({{-5, 5}, {0, 1}}))[0], 0, 5);
  expect_range(contracted(*d, "rint(x) >= 2", ranges({{-5, 5}, {0, 1}}))[0], 1.5, 5, 1e-15);
}

TEST(Contractor, LogicAndNegation) {
  const auto d = nltest::xy(-10, 10);
  // &&: both sides in turn; ||: the hull.
  const Ranges a = contracted(*d, "x >= 1 && y <= 2 && x + y >= 5", ranges({{0, 10}, {0, 10}}));
  expect_range(a[0], 3, 10);
  expect_range(a[1], 0, 2);
  const Ranges o = contracted(*d, "x <= 1 || x >= 8", ranges({{0, 10}, {0, 10}}));
  expect_range(o[0], 0, 10);
  const Ranges o2 = contracted(*d, "x <= 1 || x >= 8", ranges({{2, 10}, {0, 10}}));
  expect_range(o2[0], 8, 10);
  // The complement of the || is 1 < x < 8, closed.
  const Ranges c = contracted(*d, "x <= 1 || x >= 8", ranges({{0, 10}, {0, 10}}), Side::complement);
  expect_range(c[0], 1, 8);
  // ! swaps the sides.
  const Ranges n = contracted(*d, "!(x <= 1 || x >= 8)", ranges({{0, 10}, {0, 10}}));
  expect_range(n[0], 1, 8);
  EXPECT_TRUE(contracted(*d, "x < 1 && x > 2", ranges({{0, 10}, {0, 10}})).empty());
}

// abs(angdiff(heading, 0)) < 10 holds on [0, 10] and [350, 360).
TEST(Contractor, AngdiffAcrossTheSeam) {
  const auto d = nltest::speed_heading();
  const std::string p = "abs(angdiff(heading, 0)) < 10";
  // As plain ranges of representatives: the hull, and the complement's [10, 350].
  expect_range(contracted(*d, p, ranges({{0, 20}, {0, 360}}))[1], 0, 360);
  expect_range(contracted(*d, p, ranges({{0, 20}, {0, 360}}), Side::complement)[1], 10, 350);
  expect_range(contracted(*d, p, ranges({{0, 20}, {300, 360}}))[1], 350, 360);
  expect_range(contracted(*d, p, ranges({{0, 20}, {300, 360}}), Side::complement)[1], 300, 350);
  expect_range(contracted(*d, p, ranges({{0, 20}, {0, 20}}))[1], 0, 10);
  EXPECT_TRUE(contracted(*d, p, ranges({{0, 20}, {20, 340}})).empty());
  // As boxes of the domain: an arc through the seam keeps both sides.
  const detail::Tree t = detail::parse(*d, p, "f");
  Box b = nltest::box({{0, 20}, {300, 20}});
  ASSERT_TRUE(detail::contract(t, b));
  EXPECT_EQ(b[1], (intervote::Interval{350, 10}));
  Box e = nltest::box({{0, 20}, {300, 360}});  // [300, 360): the seam's point 0 is kept
  ASSERT_TRUE(detail::contract(t, e));
  EXPECT_EQ(e[1], (intervote::Interval{350, 360}));
  const detail::Separation s = detail::separate(t, nltest::box({{0, 20}, {340, 30}}));
  EXPECT_EQ(s.outer[1], (intervote::Interval{350, 10}));
  EXPECT_EQ(s.inner[1], (intervote::Interval{340, 30}));  // both ends are outside
  // angdiff against a moving target: heading within 10 of 20 * speed.
  const Ranges m =
      contracted(*d, "abs(angdiff(heading, 20 * speed)) <= 10", ranges({{1, 2}, {0, 360}}));
  expect_range(m[1], 10, 50, 1e-12);
}

TEST(Contractor, SeamOfBoxEquivalentDisjunction) {
  const auto d = nltest::speed_heading();
  const detail::Tree t = detail::parse(*d, "heading < 10 || heading > 350", "f");
  Box b = nltest::box({{1, 2}, {300, 20}});
  ASSERT_TRUE(detail::contract(t, b));
  EXPECT_EQ(b[1], (intervote::Interval{350, 10}));
  Box w = nltest::box({{1, 2}, {0, 360}});
  ASSERT_TRUE(detail::contract(t, w, Side::complement));
  EXPECT_EQ(w[1], (intervote::Interval{10, 350}));
}

TEST(Contractor, NumericTreeContractsNothingAndEmptyStaysEmpty) {
  const auto d = nltest::xy(-10, 10);
  expect_range(contracted(*d, "x + y", ranges({{0, 1}, {0, 1}}))[0], 0, 1);
  EXPECT_TRUE(contracted(*d, "sqrt(x) <= 1", ranges({{-3, -1}, {0, 1}})).empty());
  EXPECT_TRUE(contracted(*d, "sqrt(x) <= 1", ranges({{-3, -1}, {0, 1}}), Side::complement).empty());
}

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
