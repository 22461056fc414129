// HC4Revise over the expression tree: hand-computed contractions (the properties are in
// contractor_property_test.cpp).

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "expression_tree.hpp"
#include "nlopt_support.hpp"

namespace {

using intervote::Box;
using intervote::Point;
namespace detail = intervote::nlopt::detail;
using detail::Side;
using R = detail::Interval;  // a plain range
using Ranges = detail::Ranges;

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

// contract_union keeps apart what the hull contraction joins: a disjunction's branches, and the
// two ranges of abs and min (hand-computed: |x - 2| >= 1 on [0, 5] is [0, 1] and [3, 5]; the
// sector min(|h - 100|, 360 - |h - 100|) <= 25 on [0, 360] is [75, 125]).
TEST(Contractor, UnionKeepsPreimagesApart) {
  const auto d = nltest::xy(-10, 10);
  const detail::Tree t = detail::parse(*d, "abs(x - 2) >= 1", "f");
  intervote::BoxList out;
  ASSERT_TRUE(detail::contract_union(t, nltest::box({{0, 5}, {0, 1}}), Side::set, out));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0][0], (intervote::Interval{3, 5}));
  EXPECT_EQ(out[1][0], (intervote::Interval{0, 1}));
  // The hull contraction of the same predicate keeps the whole range.
  Box b = nltest::box({{0, 5}, {0, 1}});
  ASSERT_TRUE(detail::contract(t, b));
  EXPECT_EQ(b[0], (intervote::Interval{0, 5}));

  const auto sh = nltest::speed_heading();
  const detail::Tree sector =
      detail::parse(*sh, "min(abs(heading - 100), 360 - abs(heading - 100)) <= 25", "f");
  out.clear();
  ASSERT_TRUE(detail::contract_union(sector, nltest::box({{1, 2}, {0, 360}}), Side::set, out));
  ASSERT_EQ(out.size(), 1u);  // the other branch, 360 - |h - 100| <= 25, is empty on [0, 360]
  expect_range(R(out[0][1].lo, out[0][1].hi), 75, 125, 1e-12);
  // Its complement: the two arcs on either side, apart.
  out.clear();
  ASSERT_TRUE(
      detail::contract_union(sector, nltest::box({{1, 2}, {0, 360}}), Side::complement, out));
  ASSERT_EQ(out.size(), 2u);
}

// Deeply nested branching stays bounded: 40 nested abs each with a two-range preimage would be
// 2^40 backward passes; the union stops branching after a few and joins the rest (sound).
TEST(Contractor, NestedBranchingIsBounded) {
  const auto d = nltest::xy(-10, 10);
  std::string e = "x";
  for (int k = 0; k < 40; ++k)
    e = "abs(" + e + " - 0.1)";
  const detail::Tree t = detail::parse(*d, e + " >= 0.05", "f");
  intervote::BoxList out;
  detail::contract_union(t, nltest::box({{-10, 10}, {0, 1}}), Side::set, out, 8);
  EXPECT_LE(out.size(), 8u);
  // Sound at points: every sampled x where the predicate holds lies in some box.
  for (double x = -10; x <= 10; x += 0.01) {
    const double px[] = {x, 0.5};
    if (detail::holds(t, px) != detail::Truth::yes) continue;
    bool in = false;
    for (const Box& o : out)
      in = in || (o[0].lo <= x && x <= o[0].hi);
    EXPECT_TRUE(in) << x;
  }
}

TEST(Contractor, NumericTreeContractsNothingAndEmptyStaysEmpty) {
  const auto d = nltest::xy(-10, 10);
  expect_range(contracted(*d, "x + y", ranges({{0, 1}, {0, 1}}))[0], 0, 1);
  EXPECT_TRUE(contracted(*d, "sqrt(x) <= 1", ranges({{-3, -1}, {0, 1}})).empty());
  EXPECT_TRUE(contracted(*d, "sqrt(x) <= 1", ranges({{-3, -1}, {0, 1}}), Side::complement).empty());
}

}  // namespace
