// Expression: the copied instruction list evaluates as muparser itself does; errors name the
// field and the culprit.

#include <cmath>
#include <numbers>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <muParser.h>

#include "intervote/error.hpp"
#include "intervote/nlopt/expression.hpp"
#include "intervote/nlopt/predicate_restriction.hpp"
#include "nlopt_support.hpp"

namespace {

using intervote::InputError;
using intervote::Point;
using intervote::nlopt::Expression;

// muparser's own evaluation of the same text, with accurate constants (its _pi is
// 3.141592653589 when built with GCC).
class Reference {
 public:
  Reference(const intervote::Domain& d, const std::string& text) : slots_(d.size()) {
    p_.DefineConst("_pi", std::numbers::pi);
    p_.DefineConst("_e", std::numbers::e);
    for (std::size_t i = 0; i < d.size(); ++i)
      p_.DefineVar(d[i].name, &slots_[i]);
    p_.SetExpr(text);
  }
  double eval(const Point& x) {
    for (std::size_t i = 0; i < x.size(); ++i)
      slots_[i] = x[i];
    return p_.Eval();
  }

 private:
  std::vector<double> slots_;
  mu::Parser p_;
};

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
    Reference ref(*d, text);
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
  Reference ref(*d, text);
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

// Compiling takes muparser's lock; compiled expressions are shared freely.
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

TEST(Expression, SyntaxErrorsNameTheFieldAndPosition) {
  EXPECT_NE(error_of("speed <").find("f: syntax error"), std::string::npos);
  EXPECT_NE(error_of("speed <").find("position"), std::string::npos);
  EXPECT_NE(error_of("").find("syntax error"), std::string::npos);
  EXPECT_NE(error_of("(speed < 1").find("syntax error"), std::string::npos);
  EXPECT_EQ(error_of("foo(speed) < 1"), "f: unknown function 'foo' at position 0");
  EXPECT_NE(error_of("sin() < 1").find("Too few parameters"), std::string::npos);
}

TEST(Expression, UnknownVariablesAreNamed) {
  const std::string m = error_of("sped * tan(heading) < 10", "behaviors[0].restrict[1].keep.where");
  EXPECT_EQ(m,
            "behaviors[0].restrict[1].keep.where: unknown variable 'sped' (the components are "
            "speed, heading)");
}

TEST(Expression, UnsupportedConstructsAreRefused) {
  EXPECT_NE(error_of("speed > 0 ? 1 : 2").find("?:"), std::string::npos);
  EXPECT_NE(error_of("speed == 1").find("=="), std::string::npos);
  EXPECT_NE(error_of("speed != 1").find("!="), std::string::npos);
  EXPECT_NE(error_of("speed < 1, heading < 2").find("comma"), std::string::npos);
  EXPECT_NE(error_of("(speed < 1) + 2 > 0").find("&& and ||"), std::string::npos);
  EXPECT_NE(error_of("speed < heading < 3").find("a < b && b < c"), std::string::npos);
  EXPECT_NE(error_of("speed && heading").find("combine comparisons"), std::string::npos);
  EXPECT_NE(error_of("speed = 3").find("f:"), std::string::npos);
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
