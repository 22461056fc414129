// polygonise: area and membership within the stated tolerance, holes, seams, orientation.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "intervote/error.hpp"
#include "intervote/nlopt/polygonise.hpp"
#include "nlopt_support.hpp"

namespace {

using intervote::Box;
using intervote::Point;
using intervote::Verdict;
using intervote::nlopt::area;
using intervote::nlopt::contains;
using intervote::nlopt::polygonise;
using intervote::nlopt::PredicateRestriction;
using intervote::nlopt::Ring;
using Mode = PredicateRestriction::Mode;
using nltest::box;

double signed_area(const Ring& r) {
  double s = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const auto& p = r[k];
    const auto& q = r[(k + 1) % r.size()];
    s += p[0] * q[1] - q[0] * p[1];
  }
  return s / 2;
}

// Membership of sampled points whose neighbourhood of two cells is certified by classify():
// away from the boundary band, the polygons and the restriction agree.
void expect_membership(const PredicateRestriction& r,
                       const std::vector<intervote::nlopt::Polygon>& p, const Box& b,
                       double tolerance, int samples) {
  const intervote::Domain& d = r.domain();
  intervote::Rng rng(17);
  int checked = 0;
  for (int k = 0; k < samples; ++k) {
    const Point x = nltest::sample(d, b, rng, 99);
    Box around = b;
    double t[2];
    for (int c = 0; c < 2; ++c) {
      const double w = intervote::width(d[c], b[c]);
      t[c] = intervote::wrap(d[c], x[c]) - b[c].lo;
      if (d[c].circular && t[c] < 0) t[c] += d[c].width();
      const double lo = std::max(0.0, t[c] - 2 * tolerance * w);
      const double hi = std::min(w, t[c] + 2 * tolerance * w);
      around[c] = {b[c].lo + lo, b[c].lo + hi};
      if (d[c].circular) {
        around[c] = {intervote::wrap(d[c], b[c].lo + lo), intervote::wrap(d[c], b[c].lo + hi)};
        if (around[c].hi == d[c].min) around[c].hi = d[c].max;
      }
    }
    const Verdict v = r.classify(around);
    if (v == Verdict::boundary) continue;
    ++checked;
    EXPECT_EQ(contains(p, {b[0].lo + t[0], b[1].lo + t[1]}), v == Verdict::inside)
        << "at " << x[0] << ", " << x[1];
  }
  EXPECT_GT(checked, samples / 2);
}

TEST(Polygonise, DiscAreaAndMembership) {
  const auto d = nltest::xy(-1, 1);
  const auto r =
      PredicateRestriction::from_expression(d, "(x - 0.1)^2 + (y + 0.2)^2 <= 0.25", Mode::keep);
  const Box b = box({{-1, 1}, {-1, 1}});
  const double tol = 1.0 / 128;
  const auto p = polygonise(*r, 0, 1, b, tol);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(p[0].holes.empty());
  EXPECT_GT(signed_area(p[0].outer), 0);  // counter-clockwise
  // Chords of a circle of radius 0.5 through cells of side 2/128 lose less than
  // perimeter * cell^2 / (8 * radius) of area; allow one cell-wide band to be safe.
  const double truth = std::numbers::pi * 0.25;
  EXPECT_NEAR(area(p), truth, 2 * std::numbers::pi * 0.5 * (2 * tol) * 0.05);
  expect_membership(*r, p, b, tol, 2000);
}

TEST(Polygonise, AnnulusHasAHole) {
  const auto d = nltest::xy(-1, 1);
  const auto r = PredicateRestriction::from_expression(d, "x^2 + y^2 <= 0.64 && x^2 + y^2 >= 0.09",
                                                       Mode::keep);
  const Box b = box({{-1, 1}, {-1, 1}});
  const auto p = polygonise(*r, 0, 1, b, 1.0 / 100);
  ASSERT_EQ(p.size(), 1u);
  ASSERT_EQ(p[0].holes.size(), 1u);
  EXPECT_LT(signed_area(p[0].holes[0]), 0);  // clockwise
  EXPECT_NEAR(area(p), std::numbers::pi * (0.64 - 0.09), 0.01);
  EXPECT_FALSE(contains(p, {0, 0}));
  EXPECT_TRUE(contains(p, {0.5, 0.1}));
  EXPECT_FALSE(contains(p, {0.9, 0.9}));
}

TEST(Polygonise, ForbidAndBorder) {
  const auto d = nltest::xy(-1, 1);
  const auto r = PredicateRestriction::from_expression(d, "x^2 + y^2 <= 0.25", Mode::forbid);
  const Box b = box({{-1, 1}, {-1, 1}});
  const auto p = polygonise(*r, 0, 1, b, 1.0 / 64);
  // The square with a disc-shaped hole; the border's corners are exact.
  ASSERT_EQ(p.size(), 1u);
  ASSERT_EQ(p[0].holes.size(), 1u);
  EXPECT_EQ(p[0].outer.size(), 4u);  // collinear border vertices dropped
  EXPECT_NEAR(area(p), 4 - std::numbers::pi * 0.25, 0.01);
  // Keep the whole box: one square.
  const auto all = PredicateRestriction::from_expression(d, "x < 5", Mode::keep);
  const auto sq = polygonise(*all, 0, 1, b, 1.0 / 16);
  ASSERT_EQ(sq.size(), 1u);
  EXPECT_EQ(sq[0].outer.size(), 4u);
  EXPECT_EQ(area(sq), 4.0);
  const auto none = PredicateRestriction::from_expression(d, "x > 5", Mode::keep);
  EXPECT_TRUE(polygonise(*none, 0, 1, b, 1.0 / 16).empty());
}

// The paper's coupled restriction over speed [0, 20] and the whole heading circle.
TEST(Polygonise, SpeedTimesTan) {
  const auto d = nltest::speed_heading();
  const auto r =
      PredicateRestriction::from_expression(d, "speed * tan(heading * _pi / 180) < 10", Mode::keep);
  const Box b = box({{0, 20}, {0, 360}});
  const double tol = 1.0 / 256;
  const auto p = polygonise(*r, 0, 1, b, tol);
  // Infeasible where tan h > 10 / s: h in (atan(10/s), 90) and (180 + atan(10/s), 270), each
  // atan(s/10) degrees wide. Its area is 2 * (180/pi) * (20 atan 2 - 5 ln 5).
  const double infeasible =
      2 * (180 / std::numbers::pi) * (20 * std::atan(2.0) - 5 * std::log(5.0));
  const double truth = 20 * 360 - infeasible;
  EXPECT_NEAR(area(p), truth, 20 * 360 * 2 * tol);
  expect_membership(*r, p, b, tol, 3000);
}

TEST(Polygonise, ArcThroughTheSeamIsUnwrapped) {
  const auto d = nltest::speed_heading();
  const auto r = PredicateRestriction::from_expression(d, "heading > 355", Mode::keep);
  const Box b = box({{0, 2}, {350, 10}});
  const auto p = polygonise(*r, 0, 1, b, 1.0 / 64);
  ASSERT_EQ(p.size(), 1u);
  // Coordinates run from 350 to 370; headings 355..360 are admitted (0..10 are not).
  EXPECT_NEAR(area(p), 2 * 5, 2 * 20.0 / 64);
  EXPECT_TRUE(contains(p, {1, 358}));
  EXPECT_FALSE(contains(p, {1, 365}));
  EXPECT_FALSE(contains(p, {1, 352}));
}

TEST(Polygonise, RefusesWhatItCannotDraw) {
  const auto d = nltest::xyz();
  const auto r = PredicateRestriction::from_expression(d, "x + y + z < 1", Mode::keep);
  EXPECT_THROW(polygonise(*r, 0, 1, box({{-1, 1}, {-1, 1}, {-1, 1}}), 0.1), intervote::InputError);
  EXPECT_NO_THROW(polygonise(*r, 0, 1, box({{-1, 1}, {-1, 1}, {0.5, 0.5}}), 0.1));
  EXPECT_THROW(polygonise(*r, 0, 0, box({{-1, 1}, {-1, 1}, {0, 0}}), 0.1), intervote::InputError);
  EXPECT_THROW(polygonise(*r, 0, 1, box({{-1, 1}, {0, 0}, {0, 0}}), 0.1), intervote::InputError);
  EXPECT_THROW(polygonise(*r, 0, 1, box({{-1, 1}, {-1, 1}, {0, 0}}), 0), intervote::InputError);
}

}  // namespace
