// Point and box evaluation of a Tree: one postfix loop, with the comparison and logic rules of
// each reading (muparser's truth values, the g <= 0 form, three-valued truth).

#include "expression_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace intervote::nlopt::detail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <class T>
using Values = boost::container::small_vector<T, 32>;

double angdiff_value(double a, double b, double period) {
  const double r = std::remainder(a - b, period);
  return r == -period / 2 ? period / 2 : r;
}

// angdiff's enclosure (contract.cpp) steps through the periods a - b spans with a double
// counter, which stops moving past 2^53 periods (angdiff(h, 5e18) never returned). Beyond 2^40
// periods from 0, the whole range [-P/2, P/2] instead: sound, not tight. An infinite bound
// (angdiff(h, 1/0)) has no angle: maybe undefined, as the point value is NaN there.
Enclosure angdiff_enclosure(const Enclosure& a, const Enclosure& b, double period) {
  const double far = 0x1p40 * period;
  auto near = [far](const Enclosure& e) {
    return std::fabs(e.lower()) <= far && std::fabs(e.upper()) <= far;
  };
  auto finite = [](const Enclosure& e) {
    return std::isfinite(e.lower()) && std::isfinite(e.upper());
  };
  if (a.empty() || b.empty() || (near(a) && near(b))) return angdiff(a, b, period);
  return {-period / 2, period / 2,
          a.maybe_undefined() || b.maybe_undefined() || !finite(a) || !finite(b)};
}

// How comparisons and logic read; numbers are the same in every reading (but min, max and pow).
struct GForm {
  static double number(double v) { return v; }
  static double compare(TreeOp op, double a, double b) {
    return op == TreeOp::less || op == TreeOp::less_equal ? a - b : b - a;
  }
  static double logic(TreeOp op, double a, double b) {
    if (op == TreeOp::logical_and) return both(a, b);
    if (op == TreeOp::logical_or) return either(a, b);
    return -a;
  }
  static double minmax(TreeOp op, double a, double b) { return apply_real(op, a, b); }
  static double apply_real(TreeOp op, double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return kNaN;
    return op == TreeOp::min ? std::min(a, b) : std::max(a, b);
  }
  // std::pow gives 1 for NaN^0 and 1^NaN; an undefined operand leaves the power undefined, as
  // over boxes (log2(-1)^0 has no real value).
  static double power(double a, double b) {
    return std::isnan(a) || std::isnan(b) ? kNaN : std::pow(a, b);
  }
};

struct Muparser {
  static double number(double v) { return v; }
  static double compare(TreeOp op, double a, double b) {
    switch (op) {
      case TreeOp::less:
        return a < b;
      case TreeOp::less_equal:
        return a <= b;
      case TreeOp::greater:
        return a > b;
      default:
        return a >= b;
    }
  }
  static double logic(TreeOp op, double a, double b) {
    if (op == TreeOp::logical_and) return a != 0 && b != 0;
    if (op == TreeOp::logical_or) return a != 0 || b != 0;
    return a == 0;
  }
  // std::min / std::max: a NaN in second position is skipped.
  static double minmax(TreeOp op, double a, double b) {
    return op == TreeOp::min ? std::min(a, b) : std::max(a, b);
  }
  static double power(double a, double b) { return std::pow(a, b); }
};

// Truth as 0 (no), 1 (yes), NaN (undefined).
struct ThreeValued {
  // An infinite intermediate value has no real meaning (1/0, log(0)): undefined.
  static double number(double v) { return std::isfinite(v) ? v : kNaN; }
  static double compare(TreeOp op, double a, double b) {
    if (!std::isfinite(a) || !std::isfinite(b)) return kNaN;
    return Muparser::compare(op, a, b);
  }
  static double logic(TreeOp op, double a, double b) {
    if (op == TreeOp::logical_not) return std::isnan(a) ? a : 1 - a;
    if (op == TreeOp::logical_and) {
      if (a == 0 || b == 0) return 0;
      return std::isnan(a) || std::isnan(b) ? kNaN : 1;
    }
    if (a == 1 || b == 1) return 1;
    return std::isnan(a) || std::isnan(b) ? kNaN : 0;
  }
  static double minmax(TreeOp op, double a, double b) { return GForm::apply_real(op, a, b); }
  static double power(double a, double b) { return GForm::power(a, b); }
};

template <class R>
double run(const Tree& t, std::span<const double> x) {
  if (x.size() != t.domain.size()) return kNaN;
  Values<double> v(t.nodes.size());
  for (std::size_t i = 0; i < t.nodes.size(); ++i) {
    const Node& n = t.nodes[i];
    const double a = v[n.left], b = v[n.right];
    switch (n.op) {
      case TreeOp::constant:
        v[i] = n.value;
        break;
      case TreeOp::variable:
        v[i] = R::number(wrap(t.domain[n.var], x[n.var]));
        break;
      case TreeOp::min:
      case TreeOp::max:
        v[i] = R::number(R::minmax(n.op, a, b));
        break;
      case TreeOp::angdiff:
        v[i] = R::number(angdiff_value(a, b, n.value));
        break;
      case TreeOp::pow:
        v[i] = R::number(R::power(a, b));
        break;
      default:
        if (is_comparison(n.op))
          v[i] = R::compare(n.op, a, b);
        else if (is_logic(n.op))
          v[i] = R::logic(n.op, a, b);
        else
          v[i] = R::number(apply(n.op, a, b));
    }
  }
  return v.back();
}

}  // namespace

// One numeric operation in double (also what constant folding computes).
double apply(TreeOp op, double a, double b) {
  switch (op) {
    case TreeOp::negate:
      return -a;
    case TreeOp::add:
      return a + b;
    case TreeOp::sub:
      return a - b;
    case TreeOp::mul:
      return a * b;
    case TreeOp::div:
      return a / b;
    case TreeOp::pow:
      return std::pow(a, b);
    case TreeOp::sin:
      return std::sin(a);
    case TreeOp::cos:
      return std::cos(a);
    case TreeOp::tan:
      return std::tan(a);
    case TreeOp::asin:
      return std::asin(a);
    case TreeOp::acos:
      return std::acos(a);
    case TreeOp::atan:
      return std::atan(a);
    case TreeOp::sinh:
      return std::sinh(a);
    case TreeOp::cosh:
      return std::cosh(a);
    case TreeOp::tanh:
      return std::tanh(a);
    case TreeOp::asinh:
      return std::asinh(a);
    case TreeOp::acosh:
      return std::acosh(a);
    case TreeOp::atanh:
      return std::atanh(a);
    case TreeOp::exp:
      return std::exp(a);
    case TreeOp::ln:
      return std::log(a);
    case TreeOp::log2:
      return std::log2(a);
    case TreeOp::log10:
      return std::log10(a);
    case TreeOp::sqrt:
      return std::sqrt(a);
    case TreeOp::abs:
      return std::fabs(a);
    case TreeOp::sign:
      return std::isnan(a) ? a : a < 0 ? -1.0 : a > 0 ? 1.0 : 0.0;
    case TreeOp::rint:
      return std::floor(a + 0.5);
    case TreeOp::atan2:
      return std::atan2(a, b);
    case TreeOp::min:
    case TreeOp::max:
      return GForm::apply_real(op, a, b);
    default:
      return kNaN;
  }
}

double muparser_value(const Tree& t, std::span<const double> x) {
  return run<Muparser>(t, x);
}

double evaluate(const Tree& t, std::span<const double> x) {
  return run<GForm>(t, x);
}

Truth holds(const Tree& t, std::span<const double> x) {
  const double r = run<ThreeValued>(t, x);
  return std::isnan(r) ? Truth::undefined : r == 1 ? Truth::yes : Truth::no;
}

Enclosure forward(const Node& n, const Enclosure& a, const Enclosure& b) {
  switch (n.op) {
    case TreeOp::constant:
      return Enclosure(n.value);
    case TreeOp::negate:
      return -a;
    case TreeOp::add:
      return a + b;
    case TreeOp::sub:
      return a - b;
    case TreeOp::mul:
      return a * b;
    case TreeOp::div:
      return a / b;
    case TreeOp::pow:
      return pow(a, b);
    case TreeOp::sin:
      return sin(a);
    case TreeOp::cos:
      return cos(a);
    case TreeOp::tan:
      return tan(a);
    case TreeOp::asin:
      return asin(a);
    case TreeOp::acos:
      return acos(a);
    case TreeOp::atan:
      return atan(a);
    case TreeOp::sinh:
      return sinh(a);
    case TreeOp::cosh:
      return cosh(a);
    case TreeOp::tanh:
      return tanh(a);
    case TreeOp::asinh:
      return asinh(a);
    case TreeOp::acosh:
      return acosh(a);
    case TreeOp::atanh:
      return atanh(a);
    case TreeOp::exp:
      return exp(a);
    case TreeOp::ln:
      return log(a);
    case TreeOp::log2:
      return log2(a);
    case TreeOp::log10:
      return log10(a);
    case TreeOp::sqrt:
      return sqrt(a);
    case TreeOp::abs:
      return abs(a);
    case TreeOp::sign:
      return sign(a);
    case TreeOp::rint:
      return rint(a);
    case TreeOp::atan2:
      return atan2(a, b);
    case TreeOp::min:
      return min(a, b);
    case TreeOp::max:
      return max(a, b);
    case TreeOp::angdiff:
      return angdiff_enclosure(a, b, n.value);
    case TreeOp::less:
    case TreeOp::less_equal:
      return a - b;
    case TreeOp::greater:
    case TreeOp::greater_equal:
      return b - a;
    case TreeOp::logical_and:
      return both(a, b);
    case TreeOp::logical_or:
      return either(a, b);
    case TreeOp::logical_not:
      return -a;
    case TreeOp::variable:
      break;
  }
  return Enclosure::undefined();
}

Enclosure enclose(const Tree& t, std::span<const Enclosure> x) {
  if (x.size() != t.domain.size()) return Enclosure::undefined();
  Values<Enclosure> v(t.nodes.size());
  for (std::size_t i = 0; i < t.nodes.size(); ++i) {
    const Node& n = t.nodes[i];
    v[i] = n.op == TreeOp::variable ? x[n.var] : forward(n, v[n.left], v[n.right]);
  }
  return v.back();
}

}  // namespace intervote::nlopt::detail
