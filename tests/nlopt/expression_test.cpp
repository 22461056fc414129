// Expression: our own parser and tree evaluate as muparser itself does (the reference, linked by
// this test only); errors name the field, the culprit and its column.

#include <cmath>
#include <numbers>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "intervote/error.hpp"
#include "intervote/nlopt/expression.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "muparser_reference.hpp"
#include "nlopt_support.hpp"

namespace {

using intervote::InputError;
using intervote::Point;
using intervote::nlopt::Expression;

// Functions whose muparser definitions are the libm ones (asinh, acosh, atanh and log2 are
// formulas in muparser; see the next test).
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
};

TEST(Expression, PointValuesAgreeWithMuparserEval) {
  const auto d = nltest::xyz();
  intervote::Rng rng(1);
  long compared = 0;
  for (const char* text : kExpressions) {
    const Expression e(*d, text);
    nltest::MuparserReference ref(*d, text);
    for (int k = 0; k < 3000; ++k) {
      const Point x{rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4)};
      const double ours = e.value(x), theirs = ref.eval(x);
      ASSERT_TRUE(ours == theirs || (std::isnan(ours) && std::isnan(theirs)))
          << text << " at " << x[0] << ", " << x[1] << ", " << x[2] << ": " << ours << " vs "
          << theirs;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 15 * 3000);
}

TEST(Expression, FormulaFunctionsAgreeWithMuparserToRounding) {
  const auto d = nltest::xyz();
  const std::string text = "log2(abs(x)+1) + asinh(y) + acosh(abs(z)+1) + atanh(x/5)";
  const Expression e(*d, text);
  nltest::MuparserReference ref(*d, text);
  intervote::Rng rng(2);
  for (int k = 0; k < 2000; ++k) {
    const Point x{rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4)};
    EXPECT_NEAR(e.value(x), ref.eval(x), 1e-12 * (1 + std::fabs(ref.eval(x))));
  }
}

// The g <= 0 form agrees in sign with the truth value wherever it is defined.
TEST(Expression, PredicateFormMatchesTruthValue) {
  const auto d = nltest::xyz();
  intervote::Rng rng(3);
  for (const char* text : kExpressions) {
    const Expression e(*d, text);
    if (!e.is_predicate()) continue;
    for (int k = 0; k < 3000; ++k) {
      const Point x{rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4)};
      const double g = e.evaluate(x);
      if (std::isnan(g) || g == 0) continue;
      EXPECT_EQ(e.value(x), g < 0 ? 1.0 : 0.0) << text << " g=" << g;
    }
  }
}

// Parsing shares no state; parsed expressions are shared freely.
TEST(Expression, CompilesFromSeveralThreads) {
  const auto d = nltest::xyz();
  std::vector<std::thread> threads;
  threads.reserve(4);
  std::vector<int> wrong(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < 40; ++k) {
        const Expression e(*d, kExpressions[(k + t) % 15]);
        if (e.size() == 0) ++wrong[t];
      }
    });
  for (std::thread& th : threads)
    th.join();
  for (int w : wrong)
    EXPECT_EQ(w, 0);
}

TEST(Expression, KindsAndVariables) {
  const auto d = nltest::speed_heading();
  const Expression p(*d, "speed * tan(heading * _pi / 180) < 10");
  EXPECT_TRUE(p.is_predicate());
  EXPECT_EQ(p.variables(), (std::vector<std::size_t>{0, 1}));
  const Expression n(*d, "heading / 2");
  EXPECT_FALSE(n.is_predicate());
  EXPECT_EQ(n.variables(), (std::vector<std::size_t>{1}));
  EXPECT_EQ(Expression(*d, "_pi").value(Point{0, 0}), std::numbers::pi);
  // Closure: a strict comparison's boundary belongs to the set in g form.
  const Expression lt(*d, "speed < 3");
  EXPECT_EQ(lt.value(Point{3, 0}), 0.0);
  EXPECT_EQ(lt.evaluate(Point{3, 0}), 0.0);
}

TEST(Expression, CircularComponentsAreReadOnTheCircle) {
  const auto d = nltest::speed_heading();
  const Expression e(*d, "heading");
  EXPECT_EQ(e.evaluate(Point{0, 360}), 0.0);
  EXPECT_EQ(e.evaluate(Point{0, -10}), 350.0);
  EXPECT_EQ(e.evaluate(Point{0, 725}), 5.0);
}

std::string error_of(const std::string& text, const std::string& field = "f") {
  const auto d = nltest::speed_heading();
  try {
    Expression e(*d, text, field);
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field);
    return e.what();
  }
  return "no error";
}

// Every message ends with the column (1-based) of the culprit.
TEST(Expression, SyntaxErrorsNameTheFieldAndColumn) {
  EXPECT_EQ(error_of("speed <"), "f: unexpected end of the expression at column 8");
  EXPECT_EQ(error_of(""), "f: empty expression at column 1");
  EXPECT_EQ(error_of("(speed < 1"), "f: ')' expected at column 11");
  EXPECT_EQ(error_of("speed < 1 + sin(heading"), "f: ')' or ',' expected at column 24");
  EXPECT_EQ(error_of("foo(speed) < 1"), "f: unknown function 'foo' at column 1");
  EXPECT_EQ(error_of("speed < 2 * bar(1)"), "f: unknown function 'bar' at column 13");
  EXPECT_EQ(error_of("sin() < 1"), "f: too few arguments to sin at column 1");
}

TEST(Expression, UnknownVariablesAreNamed) {
  const std::string field = "behaviors[0].restrict[1].keep.where";
  EXPECT_EQ(error_of("sped * tan(heading) < 10", field),
            field + ": unknown variable 'sped' (the components are speed, heading) at column 1");
  EXPECT_EQ(error_of("speed * tan(sped) < 10", field),
            field + ": unknown variable 'sped' (the components are speed, heading) at column 13");
}

TEST(Expression, UnsupportedConstructsAreRefused) {
  EXPECT_EQ(
      error_of("speed > 0 ? 1 : 2"),
      "f: the ?: operator is not supported (combine comparisons with && and ||) at column 11");
  EXPECT_EQ(error_of("speed == 1"),
            "f: == is not supported: a restriction needs a g(x) <= 0 form (write abs(a - b) <= "
            "tolerance) at column 7");
  EXPECT_NE(error_of("speed != 1").find("!= is not supported"), std::string::npos);
  EXPECT_EQ(error_of("speed < 1, heading < 2"),
            "f: one expression expected, not a comma-separated list at column 10");
  EXPECT_EQ(error_of("(speed < 1) + 2 > 0"),
            "f: comparisons can only be combined with && and || (a truth value is not a number) "
            "at column 8");
  EXPECT_NE(error_of("speed < heading < 3").find("a < b && b < c"), std::string::npos);
  EXPECT_NE(error_of("speed && heading").find("combine comparisons"), std::string::npos);
  EXPECT_EQ(error_of("speed = 3"), "f: assignments are not supported at column 7");
}

TEST(Expression, RestrictionNeedsAPredicate) {
  const auto d = nltest::speed_heading();
  using intervote::nlopt::PredicateRestriction;
  try {
    PredicateRestriction::from_expression(d, "speed + 1", PredicateRestriction::Mode::keep, "w");
    FAIL() << "a numeric formula was accepted as a restriction";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "w");
    EXPECT_NE(std::string(e.what()).find("expected a predicate"), std::string::npos);
  }
}

}  // namespace
