// The expression tree's own parser, which Expression runs on: with muparser itself as the oracle,
// fixed and random formulas evaluate to the same doubles (within rounding); errors name the
// field and the column; ! and angdiff.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "expression_tree.hpp"
#include "formula_support.hpp"
#include "intervote/error.hpp"
#include "intervote/nlopt/expression.hpp"
#include "muparser_reference.hpp"
#include "nlopt_support.hpp"

namespace {

using intervote::InputError;
using intervote::Point;
using intervote::nlopt::Expression;
namespace detail = intervote::nlopt::detail;

// Equal, both NaN, or within a few ulps of the larger magnitude.
bool close(double a, double b, double ulps = 8) {
  if (a == b || (std::isnan(a) && std::isnan(b))) return true;
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  const double scale = std::max(std::fabs(a), std::fabs(b));
  return std::fabs(a - b) <= ulps * std::numeric_limits<double>::epsilon() * scale;
}

const char* const kExpressions[] = {
    "x*x + 2*x - 3*(y^2) >= -1 && (1/y <= 2 || x > 0)",
    "x*tan(y*_pi/180) < 10",
    "sqrt(x) + ln(y) < 1",
    "2*x + 3 - x/4 + z*z*z > y^3 - 1",
    "(x-y)*(x+y) <= z^0.5 || -x > 2",
    "sin(x)*cos(y) + exp(-z) < 0.5 && abs(x-z) <= 3",
    "min(x, y, z) > -1 && max(x, 2*y) < 4",
    "x^2 + y^2 + z^2 < 4 && x^-1 > 0.1",
    "atan(x/y) - asin(z/4) < 0.3 || acos(x/4) >= 2",
    "log10(abs(x)+1) + exp(y/2) + log(z+4) >= 2.5",
    "sinh(x/3) + cosh(y/3) - tanh(z) > 1",
    "sum(x, y, z) / 3 - avg(x, y, z) + sign(x) * rint(y) > 0",
    "atan2(y, x) > 1 || x^4 - 2*x^3 + x + -y + +z < 3",
    "x * y - z / 2 + _e * _pi",
    "2^x + x^(1/3) - (y + 1)^2",
    "-x^2 + 2^-y^2 - -z",
    "log2(abs(x)+1) + asinh(y) + acosh(abs(z)+1) + atanh(x/5)",
    "1e-3 * x + .5 * y + 2.5E+1 * z < 7",
};

// What the intermediate values at x say about a comparison with muparser: the largest magnitude
// (its optimiser reassociates some sums and products, x*a + b, constants gathered, so the two
// evaluations may differ by a few ulps of the terms rather than of the result), and whether sign
// meets a NaN (muparser's sign(NaN) is 0; ours stays undefined, NaN; a constant folded to NaN
// may have been such a sign), and whether asinh meets an argument below -1 (muparser computes
// it as log(v + sqrt(v * v + 1)), which cancels there: ~1e-12 relative at v = -54, and a power
// with that exponent multiplies the error).
struct Intermediates {
  double magnitude = 0;
  bool sign_of_nan = false;
  bool inexact_reference = false;
};
Intermediates inspect(const detail::Tree& t, const Point& x) {
  std::vector<double> v(t.nodes.size());
  Intermediates r;
  for (std::size_t i = 0; i < t.nodes.size(); ++i) {
    const detail::Node& n = t.nodes[i];
    if (n.op == detail::TreeOp::constant)
      v[i] = n.value;
    else if (n.op == detail::TreeOp::variable)
      v[i] = x[n.var];
    else if (detail::is_comparison(n.op))
      v[i] = v[n.left] - v[n.right];
    else if (detail::is_logic(n.op))
      v[i] = 0;
    else if (n.op == detail::TreeOp::min || n.op == detail::TreeOp::max)  // as muparser's
      v[i] = n.op == detail::TreeOp::min ? std::min(v[n.left], v[n.right])
                                         : std::max(v[n.left], v[n.right]);
    else
      v[i] = detail::apply(n.op, v[n.left], v[n.right]);
    if (std::isfinite(v[i])) r.magnitude = std::max(r.magnitude, std::fabs(v[i]));
    if (n.op == detail::TreeOp::sign && std::isnan(v[n.left])) r.sign_of_nan = true;
    if (n.op == detail::TreeOp::constant && std::isnan(n.value)) r.sign_of_nan = true;
    if (n.op == detail::TreeOp::asinh && v[n.left] < -1) r.inexact_reference = true;
  }
  return r;
}

// Compares Expression (the tree) with muparser at n random points; returns the number of
// mismatches and reports the first.
int compare(const intervote::Domain& d, const std::string& text, intervote::Rng& rng, int n) {
  const Expression e(d, text);
  nltest::MuparserReference mu(d, text);
  // muparser's optimiser may drop a variable whose term folds to a constant (y^(-log(1)) is
  // y^0), but its token reader lists every name the text uses; so does the tree.
  EXPECT_EQ(e.variables(), mu.variables()) << text;
  int wrong = 0;
  for (int k = 0; k < n; ++k) {
    const Point x{rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4)};
    const double v = e.value(x), v_mu = mu.eval(x), g = e.evaluate(x);
    const Intermediates in = inspect(e.tree(), x);
    if (in.sign_of_nan || in.inexact_reference) continue;
    const double tol = 256 * std::numeric_limits<double>::epsilon() * in.magnitude;
    auto near = [&](double a, double b) {
      return close(a, b) || (std::isfinite(a) && std::isfinite(b) && std::fabs(a - b) <= tol);
    };
    // A truth value may differ only where g is within rounding of 0.
    bool ok = near(v, v_mu) || (e.is_predicate() && std::fabs(g) <= tol);
    if (e.is_predicate()) {
      // g <= 0 form: negative where muparser's comparisons hold, positive where they do not.
      if (std::isfinite(g) && std::fabs(g) > tol) ok = ok && (g < 0) == (v_mu == 1);
    } else {
      // A number's g is its value, but that min and max do not skip a NaN.
      ok = ok && (close(g, v) || std::isnan(g));
    }
    if (ok) continue;
    if (wrong++ == 0)
      ADD_FAILURE() << text << " at " << x[0] << ", " << x[1] << ", " << x[2] << ": value " << v
                    << ", g " << g << ", muparser " << v_mu;
  }
  return wrong;
}

TEST(ExpressionTree, FixedFormulasAgreeWithMuparser) {
  const auto d = nltest::xyz();
  intervote::Rng rng(11);
  for (const char* text : kExpressions)
    EXPECT_EQ(compare(*d, text, rng, 2000), 0) << text;
}

TEST(ExpressionTree, RandomFormulasAgreeWithMuparser) {
  const auto d = nltest::xyz();
  intervote::Rng rng(12);
  nltest::FormulaGenerator gen(rng);
  int formulas = 0, wrong = 0;
  for (int k = 0; k < 1500; ++k) {
    const std::string text = k % 3 == 0 ? gen.numeric(4) : gen.predicate(3);
    wrong += compare(*d, text, rng, 200) > 0;
    ++formulas;
  }
  EXPECT_EQ(wrong, 0) << "of " << formulas << " formulas";
}

TEST(ExpressionTree, ConstantsAreFolded) {
  const auto d = nltest::xyz();
  const detail::Tree t = detail::parse(*d, "x < 2 * _pi / 180 + -(3)", "f");
  ASSERT_EQ(t.nodes.size(), 3u);
  EXPECT_EQ(t.nodes[1].op, detail::TreeOp::constant);
  EXPECT_EQ(t.nodes[1].value, 2 * std::numbers::pi / 180 + -3.0);
}

TEST(ExpressionTree, NegationIsTheComplementsClosure) {
  const auto d = nltest::xyz();
  const detail::Tree t = detail::parse(*d, "!(x < 1 && !(y >= 2)) || z > 3", "f");
  EXPECT_TRUE(t.predicate);
  // !(x < 1 && y < 2) || z > 3 = x >= 1 || y >= 2 || z > 3
  EXPECT_EQ(detail::holds(t, Point{0, 0, 0}), detail::Truth::no);
  EXPECT_EQ(detail::holds(t, Point{1, 0, 0}), detail::Truth::yes);
  EXPECT_EQ(detail::holds(t, Point{0, 2, 0}), detail::Truth::yes);
  EXPECT_EQ(detail::holds(t, Point{0, 0, 3.5}), detail::Truth::yes);
  // g form: -g of the negated side, so the boundary x = 1 belongs to both closures.
  EXPECT_EQ(detail::evaluate(detail::parse(*d, "!(x < 1)", "f"), Point{1, 0, 0}), 0.0);
  EXPECT_EQ(detail::evaluate(detail::parse(*d, "!(x < 1)", "f"), Point{3, 0, 0}), -2.0);
  // Undefined stays undefined.
  EXPECT_EQ(detail::holds(detail::parse(*d, "!(sqrt(x) < 1)", "f"), Point{-1, 0, 0}),
            detail::Truth::undefined);
  EXPECT_EQ(detail::holds(detail::parse(*d, "1/x < 1", "f"), Point{0, 0, 0}),
            detail::Truth::undefined);
}

// std::pow gives NaN^0 = 1 and 1^NaN = 1; the g <= 0 form and holds() keep such a power
// undefined, as box evaluation does. value() reads it as muparser's Eval does.
TEST(ExpressionTree, PowersOfUndefinedValuesAreUndefined) {
  const auto d = nltest::xyz();
  const detail::Tree t = detail::parse(*d, "y <= log2(-x)^0 || y <= 1^sqrt(-x)", "f");
  const Point x{0.5, 0.5, 0};
  EXPECT_TRUE(std::isnan(detail::evaluate(t, x)));
  EXPECT_EQ(detail::holds(t, x), detail::Truth::undefined);
  EXPECT_EQ(detail::muparser_value(t, x), 1.0);
  // Over the box of that point: undefined (empty), as log2(-0.5) and sqrt(-0.5) are.
  const Expression e(*d, "y <= log2(-x)^0 || y <= 1^sqrt(-x)");
  EXPECT_TRUE(e.enclose(intervote::Box{{0.5, 0.5}, {0.5, 0.5}, {0, 0}}).empty());
}

TEST(ExpressionTree, AngdiffIsTheSignedShortestDifference) {
  const auto d = nltest::speed_heading();
  const detail::Tree t = detail::parse(*d, "angdiff(heading, 0)", "f");
  EXPECT_FALSE(t.predicate);
  EXPECT_EQ(detail::evaluate(t, Point{0, 350}), -10.0);
  EXPECT_EQ(detail::evaluate(t, Point{0, 10}), 10.0);
  EXPECT_EQ(detail::evaluate(t, Point{0, 0}), 0.0);
  EXPECT_EQ(detail::evaluate(t, Point{0, 360}), 0.0);    // read at its representative
  EXPECT_EQ(detail::evaluate(t, Point{0, 180}), 180.0);  // (-P/2, P/2]
  const detail::Tree u = detail::parse(*d, "angdiff(heading, speed * 20)", "f");
  EXPECT_EQ(detail::evaluate(u, Point{5, 10}), -90.0);
  EXPECT_EQ(detail::evaluate(u, Point{10, 10}), 170.0);  // -190 on the circle
  EXPECT_EQ(detail::evaluate(u, Point{1, 190}), 170.0);
  EXPECT_EQ(detail::evaluate(u, Point{9, 0}), 180.0);  // -180 is read as 180
  const detail::Tree p = detail::parse(*d, "abs(angdiff(heading, 0)) < 10", "f");
  EXPECT_EQ(detail::holds(p, Point{0, 355}), detail::Truth::yes);
  EXPECT_EQ(detail::holds(p, Point{0, 5}), detail::Truth::yes);
  EXPECT_EQ(detail::holds(p, Point{0, 180}), detail::Truth::no);
  EXPECT_EQ(t.variables, (std::vector<std::size_t>{1}));
}

// Far from 0 (more than 2^40 periods), angdiff's enclosure is its whole range: a - b known
// exactly there once made the enclosure count periods past 2^53, where a double counter stalls
// (found by fuzz_expression).
TEST(ExpressionTree, AngdiffFarFromZeroEnclosesItsWholeRange) {
  const auto d = nltest::speed_heading();
  for (const char* text :
       {"angdiff(heading, 5e18)", "angdiff(heading, 9e45)", "angdiff(heading, speed * 1e300)"}) {
    const Expression e(*d, text);
    for (const intervote::Box& b :
         {intervote::Box{{1, 1}, {0, 0}}, intervote::Box{{1, 1}, {0, 10}}}) {
      const intervote::nlopt::Enclosure r = e.enclose(b);
      EXPECT_EQ(r.lower(), -180.0) << text;
      EXPECT_EQ(r.upper(), 180.0) << text;
      EXPECT_FALSE(r.maybe_undefined()) << text;
    }
    EXPECT_TRUE(e.enclose(intervote::Box{{1, 1}, {0, 0}}).contains(e.evaluate(Point{1, 0})))
        << text;
  }
  // An infinite argument has no angle: undefined at the point, maybe undefined over the box.
  const Expression inf(*d, "angdiff(heading, 900 / 0)");
  EXPECT_TRUE(std::isnan(inf.evaluate(Point{1, 10})));
  EXPECT_TRUE(inf.enclose(intervote::Box{{1, 1}, {0, 10}}).maybe_undefined());
  // Nearer, it stays tight (up to ulps of 3.6e14, 0.0625): 3.6e14 is 0 on the circle.
  const Expression near(*d, "angdiff(heading, 3.6e14)");
  const intervote::nlopt::Enclosure r = near.enclose(intervote::Box{{1, 1}, {0, 10}});
  EXPECT_GE(r.lower(), -0.2);
  EXPECT_LE(r.upper(), 10.2);
}

std::string error_of(const std::string& text, const std::string& field = "f") {
  const auto d = nltest::speed_heading();
  try {
    detail::parse(*d, text, field);
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field);
    return e.what();
  }
  return "no error";
}

TEST(ExpressionTree, ErrorsNameTheFieldAndColumn) {
  EXPECT_EQ(error_of("speed <"), "f: unexpected end of the expression at column 8");
  EXPECT_EQ(error_of(""), "f: empty expression at column 1");
  EXPECT_EQ(error_of("(speed < 1"), "f: ')' expected at column 11");
  EXPECT_EQ(error_of("foo(speed) < 1"), "f: unknown function 'foo' at column 1");
  EXPECT_EQ(error_of("sin() < 1"), "f: too few arguments to sin at column 1");
  EXPECT_EQ(error_of("atan2(speed) < 1"), "f: atan2 takes 2 arguments, not 1 at column 1");
  EXPECT_EQ(error_of("sped * tan(heading) < 10", "behaviors[0].restrict[1].keep.where"),
            "behaviors[0].restrict[1].keep.where: unknown variable 'sped' (the components are "
            "speed, heading) at column 1");
  EXPECT_EQ(error_of("speed < 1 )"), "f: unexpected ')' at column 11");
  EXPECT_EQ(error_of("speed $ 1"), "f: unexpected '$' at column 7");
  EXPECT_EQ(error_of("1.5.2 < speed"), "f: unexpected '.' at column 4");
  EXPECT_EQ(error_of("2x < speed"), "f: malformed number at column 1");
  EXPECT_EQ(error_of("angdiff(speed, 0) < 1"),
            "f: angdiff's first argument must be a circular component (it gives the period) at "
            "column 9");
  EXPECT_EQ(error_of("angdiff(heading + 1, 0) < 1"),
            "f: angdiff's first argument must be a circular component (it gives the period) at "
            "column 17");
}

TEST(ExpressionTree, UnsupportedConstructsAreRefused) {
  EXPECT_NE(error_of("speed > 0 ? 1 : 2").find("?:"), std::string::npos);
  EXPECT_NE(error_of("speed == 1").find("== is not supported"), std::string::npos);
  EXPECT_NE(error_of("speed != 1").find("!= is not supported"), std::string::npos);
  EXPECT_NE(error_of("speed < 1, heading < 2").find("comma"), std::string::npos);
  EXPECT_EQ(error_of("(speed < 1) + 2 > 0"),
            "f: comparisons can only be combined with && and || (a truth value is not a number) "
            "at column 8");
  EXPECT_NE(error_of("speed < heading < 3").find("a < b && b < c"), std::string::npos);
  EXPECT_NE(error_of("speed && heading").find("combine comparisons"), std::string::npos);
  EXPECT_NE(error_of("speed = 3").find("assignments"), std::string::npos);
  EXPECT_NE(error_of("!speed < 1").find("write !(x < 1)"), std::string::npos);
  EXPECT_NE(error_of("speed < 1 & heading < 2").find("write &&"), std::string::npos);
}

}  // namespace
