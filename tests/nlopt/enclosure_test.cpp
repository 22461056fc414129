// Interval evaluation: every sampled point's value lies in the box's enclosure, tan's poles
// give unbounded enclosures, and arcs through the seam are read on the circle.

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "intervote/nlopt/enclosure.hpp"
#include "intervote/nlopt/expression.hpp"
#include "nlopt_support.hpp"

namespace {

using intervote::Point;
using intervote::nlopt::Enclosure;
using intervote::nlopt::Expression;
constexpr double kInf = std::numeric_limits<double>::infinity();

const char* const kFormulas[] = {
    "x*x + 2*x - 3*(y^2)",
    "x*tan(y*_pi/180) - 10",
    "sqrt(x) + ln(y)",
    "2*x + 3 - x/4 + z*z*z - y^3",
    "(x-y)*(x+y) - z^0.5",
    "sin(x)*cos(y) + exp(-z)",
    "min(x, y, z) + max(x, 2*y)",
    "x^2 + y^2 + z^2 + x^-1",
    "atan(x/y) - asin(z/4) + acos(x/5)",
    "log10(abs(x)+1) + log2(y*y+1) + log(z+4)",
    "sinh(x/3) + cosh(y/3) - tanh(z) + asinh(x) + acosh(y+5) + atanh(z/5)",
    "sum(x, y, z) / 3 - avg(x, y, z) + sign(x) * rint(y)",
    "atan2(y, x) + x^4 - 2*x^3 + (x + 1)^2.5 + 1/(y - z)",
    "tan(x) * tan(y) / (1 + z^2)",
};

// Values computed in double may differ from the exact real value by rounding.
bool within(const Enclosure& e, double v) {
  const double slack = 1e-9 * (1 + std::fabs(v));
  return e.lower() - slack <= v && v <= e.upper() + slack;
}

TEST(Enclosure, SampledValuesLieInTheEnclosure) {
  const auto d = nltest::xyz();
  intervote::Rng rng(11);
  long samples = 0, undefined = 0;
  for (const char* text : kFormulas) {
    const Expression e(*d, text);
    for (int k = 0; k < 1500; ++k) {
      const intervote::Box b = nltest::random_box(*d, rng);
      const Enclosure r = e.enclose(b);
      for (int s = 0; s < 24; ++s) {
        const Point x = nltest::sample(*d, b, rng, s);
        const double v = e.evaluate(x);
        ++samples;
        if (std::isnan(v)) {
          ++undefined;
          ASSERT_TRUE(r.maybe_undefined()) << text << ": NaN at a point of a defined box";
          continue;
        }
        ASSERT_FALSE(r.empty()) << text << ": a value in a box proved undefined";
        ASSERT_TRUE(within(r, v)) << text << ": " << v << " outside [" << r.lower() << ", "
                                  << r.upper() << "]";
      }
    }
  }
  EXPECT_GT(samples, 0);
  EXPECT_GT(undefined, 0);  // the formulas do reach their undefined points
}

TEST(Enclosure, TanOverAWholeTurnIsUnbounded) {
  const auto d = nltest::speed_heading();
  const Expression t(*d, "tan(heading * _pi / 180)");
  const Enclosure all = t.enclose(nltest::box({{0, 1}, {0, 360}}));
  EXPECT_EQ(all.lower(), -kInf);
  EXPECT_EQ(all.upper(), kInf);
  EXPECT_TRUE(all.maybe_undefined());
  const Enclosure pole = t.enclose(nltest::box({{0, 1}, {89, 91}}));
  EXPECT_EQ(pole.lower(), -kInf);
  EXPECT_EQ(pole.upper(), kInf);
}

TEST(Enclosure, TanOverASmallArcIsTight) {
  const auto d = nltest::speed_heading();
  const Expression t(*d, "tan(heading * _pi / 180)");
  const Enclosure r = t.enclose(nltest::box({{0, 1}, {10, 20}}));
  const double lo = std::tan(10 * std::numbers::pi / 180),
               hi = std::tan(20 * std::numbers::pi / 180);
  EXPECT_LE(r.lower(), lo);
  EXPECT_GE(r.upper(), hi);
  EXPECT_LT(lo - r.lower(), 1e-13);
  EXPECT_LT(r.upper() - hi, 1e-13);
  EXPECT_FALSE(r.maybe_undefined());
}

TEST(Enclosure, ArcsThroughTheSeamAreTheirTwoRanges) {
  const auto d = nltest::speed_heading();
  const Expression h(*d, "heading");
  // [350, 10] holds headings 350..360 and 0..10: the enclosure is their hull.
  const Enclosure seam = h.enclose(nltest::box({{0, 1}, {350, 10}}));
  EXPECT_EQ(seam.lower(), 0);
  EXPECT_EQ(seam.upper(), 360);
  // [300, 360] ends at the seam: its last point is heading 0.
  const Enclosure end = h.enclose(nltest::box({{0, 1}, {300, 360}}));
  EXPECT_EQ(end.lower(), 0);
  EXPECT_EQ(end.upper(), 360);
  const Enclosure plain = h.enclose(nltest::box({{0, 1}, {10, 20}}));
  EXPECT_EQ(plain.lower(), 10);
  EXPECT_EQ(plain.upper(), 20);
  // A periodic formula is tight on each range.
  const Expression c(*d, "cos(heading * _pi / 180)");
  const Enclosure cs = c.enclose(nltest::box({{0, 1}, {350, 10}}));
  EXPECT_GT(cs.lower(), 0.98);
  EXPECT_LE(cs.upper(), 1.0 + 1e-14);
}

TEST(Enclosure, DomainsAndUndefinedPoints) {
  const Enclosure neg(-4, -1);
  EXPECT_TRUE(sqrt(neg).empty());
  EXPECT_TRUE(log(neg).empty());
  const Enclosure mixed(-1, 4);
  const Enclosure s = sqrt(mixed);
  EXPECT_TRUE(s.maybe_undefined());
  EXPECT_LE(s.lower(), 0);
  EXPECT_GE(s.upper(), 2);
  EXPECT_FALSE(sqrt(Enclosure(1, 4)).maybe_undefined());
  const Enclosure q = Enclosure(1, 2) / Enclosure(-1, 1);
  EXPECT_EQ(q.lower(), -kInf);
  EXPECT_EQ(q.upper(), kInf);
  EXPECT_TRUE(q.maybe_undefined());
  // log(0) is -inf in double, and stays in the enclosure.
  const Enclosure l0 = log(Enclosure(0, 0));
  EXPECT_EQ(l0.lower(), -kInf);
  // Outward rounding: 1/3 is strictly enclosed.
  const Enclosure third = Enclosure(1.0) / Enclosure(3.0);
  EXPECT_LT(third.lower(), third.upper());
  EXPECT_TRUE(third.contains(1.0 / 3.0));
}

// + - * / move a bound one ulp outward exactly when the rounded result is inexact (checked
// against fma, which gives the exact rounding error of a product and of a quotient's remainder).
TEST(Enclosure, BasicOperationsRoundOutwardOnlyWhenInexact) {
  intervote::Rng rng(12);
  auto draw = [&] {
    const double m = rng.uniform(-1, 1);
    const int e = static_cast<int>(rng.index(80)) - 40;
    return rng.index(8) == 0 ? std::round(m * 64) : std::ldexp(m, e);
  };
  for (int k = 0; k < 200000; ++k) {
    const double a = draw(), b = draw();
    const Enclosure p = Enclosure(a) * Enclosure(b);
    const double pr = a * b, pe = std::fma(a, b, -pr);  // exact = pr + pe
    ASSERT_TRUE(p.lower() <= pr && pr <= p.upper());
    if (pe == 0) {
      ASSERT_TRUE(p.lower() == pr && p.upper() == pr) << a << " * " << b;
    }
    if (pe > 0) {
      ASSERT_TRUE(p.lower() == pr && p.upper() > pr);
    }
    if (pe < 0) {
      ASSERT_TRUE(p.lower() < pr && p.upper() == pr);
    }
    const Enclosure s = Enclosure(a) + Enclosure(b);
    ASSERT_TRUE(s.lower() <= a + b && a + b <= s.upper());
    ASSERT_TRUE(std::nextafter(s.lower(), kInf) >= s.upper());  // at most one ulp wide
    if (b == 0) continue;
    const Enclosure q = Enclosure(a) / Enclosure(b);
    const double qr = a / b, rem = std::fma(qr, b, -a);  // qr * b - a, exactly
    ASSERT_TRUE(q.lower() <= qr && qr <= q.upper());
    // exact quotient - qr has the sign of -rem / b.
    const double sign = rem == 0 ? 0 : ((rem > 0) == (b > 0) ? -1 : 1);
    if (sign == 0) {
      ASSERT_TRUE(q.lower() == qr && q.upper() == qr) << a << " / " << b;
    }
    if (sign > 0) {
      ASSERT_TRUE(q.lower() == qr && q.upper() > qr);
    }
    if (sign < 0) {
      ASSERT_TRUE(q.lower() < qr && q.upper() == qr);
    }
  }
  EXPECT_EQ(sqrt(Enclosure(2.25)).lower(), 1.5);
  EXPECT_EQ(sqrt(Enclosure(2.25)).upper(), 1.5);
  EXPECT_LT(sqrt(Enclosure(2)).lower(), sqrt(Enclosure(2)).upper());
}

TEST(Enclosure, KleeneLogicInGForm) {
  const Enclosure t(-2, -1), f(1, 2), u = Enclosure::undefined();
  EXPECT_LE(both(t, t).upper(), 0);
  EXPECT_GT(both(t, f).lower(), 0);
  // false && undefined is false; true && undefined is undefined.
  EXPECT_GT(both(f, u).lower(), 0);
  EXPECT_FALSE(both(f, u).maybe_undefined());
  EXPECT_TRUE(both(t, u).empty());
  // true || undefined is true; false || undefined is undefined.
  EXPECT_LE(either(t, u).upper(), 0);
  EXPECT_FALSE(either(t, u).maybe_undefined());
  EXPECT_TRUE(either(f, u).empty());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(intervote::nlopt::both(1.5, nan), 1.5);
  EXPECT_TRUE(std::isnan(intervote::nlopt::both(-1.5, nan)));
  EXPECT_EQ(intervote::nlopt::either(-1.5, nan), -1.5);
  EXPECT_TRUE(std::isnan(intervote::nlopt::either(1.5, nan)));
}

}  // namespace
