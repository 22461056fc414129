// Evaluation of a Program: one loop over the instructions, written once for doubles (points)
// and for enclosures (boxes), so that both read the expression the same way.

#include <algorithm>
#include <cmath>
#include <limits>

#include "intervote/detail/small_vector.hpp"

#include "intervote/geometry/interval.hpp"
#include "program.hpp"

namespace intervote::nlopt::detail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <class T>
using Stack = boost::container::small_vector<T, 16>;

// Real-number semantics on doubles: NaN is "undefined" and propagates through min and max too.
double real_min(double a, double b) {
  return std::isnan(a) || std::isnan(b) ? kNaN : std::min(a, b);
}
double real_max(double a, double b) {
  return std::isnan(a) || std::isnan(b) ? kNaN : std::max(a, b);
}

double power(double x, double y) {
  return std::pow(x, y);
}
Enclosure power(const Enclosure& x, const Enclosure& y) {
  return pow(x, y);
}

double square(double v) {
  return v * v;
}
Enclosure square(const Enclosure& v) {
  return pow(v, Enclosure(2.0));
}
double cube(double v) {
  return v * v * v;
}
Enclosure cube(const Enclosure& v) {
  return pow(v, Enclosure(3.0));
}
double fourth(double v) {
  return v * v * v * v;
}
Enclosure fourth(const Enclosure& v) {
  return pow(v, Enclosure(4.0));
}

double load(const Program& p, std::span<const double> x, std::uint32_t i) {
  return wrap(p.domain[i], x[i]);
}
Enclosure load(const Program&, std::span<const Enclosure> x, std::uint32_t i) {
  return x[i];
}

double scaled(double v, double a, double b) {
  return v * a + b;
}
Enclosure scaled(const Enclosure& v, double a, double b) {
  const Enclosure m = a == 1 ? v : v * Enclosure(a);
  return b == 0 ? m : m + Enclosure(b);
}

// How a predicate's comparisons, logic and calls read. GForm: the g <= 0 form the restrictions
// use (a < b and a <= b hold where a - b <= 0, the closure of a < b; && and || are Kleene's).
struct GForm {
  template <class T>
  static T less(const T& a, const T& b) {
    return a - b;
  }
  template <class T>
  static T less_equal(const T& a, const T& b) {
    return a - b;
  }
  template <class T>
  static T greater(const T& a, const T& b) {
    return b - a;
  }
  template <class T>
  static T greater_equal(const T& a, const T& b) {
    return b - a;
  }
  template <class T>
  static T conjunction(const T& a, const T& b) {
    return both(a, b);
  }
  template <class T>
  static T disjunction(const T& a, const T& b) {
    return either(a, b);
  }
  template <class T>
  static T apply(Fn fn, std::span<const T> args) {
    return call(fn, args);
  }
};

// As mu::Parser::Eval computes it: comparisons and logic give 1 or 0, and min / max are
// std::min / std::max chains (which skip a NaN in second position); the other functions ours.
struct Muparser {
  static double truth(bool v) { return v ? 1.0 : 0.0; }
  static double less(double a, double b) { return truth(a < b); }
  static double less_equal(double a, double b) { return truth(a <= b); }
  static double greater(double a, double b) { return truth(a > b); }
  static double greater_equal(double a, double b) { return truth(a >= b); }
  static double conjunction(double a, double b) { return truth(a != 0 && b != 0); }
  static double disjunction(double a, double b) { return truth(a != 0 || b != 0); }
  static double apply(Fn fn, std::span<const double> args) {
    if (fn != Fn::min && fn != Fn::max) return call(fn, args);
    double r = args[0];
    for (double v : args)
      r = fn == Fn::min ? std::min(r, v) : std::max(r, v);
    return r;
  }
};

// The one interpreter: a stack machine over the instruction list, for doubles (points) and
// enclosures (boxes), with the comparison rules of R.
template <class R, class T>
T run(const Program& p, std::span<const T> x) {
  Stack<T> st;
  st.reserve(p.stack);
  auto binary = [&](auto f) {
    T b = st.back();
    st.pop_back();
    st.back() = f(st.back(), b);
  };
  for (const Instr& in : p.code) {
    switch (in.op) {
      case Op::constant:
        st.push_back(T(in.a));
        break;
      case Op::var:
        st.push_back(load(p, x, in.var));
        break;
      case Op::var_mul:
        st.push_back(scaled(load(p, x, in.var), in.a, in.b));
        break;
      case Op::var_pow2:
        st.push_back(square(load(p, x, in.var)));
        break;
      case Op::var_pow3:
        st.push_back(cube(load(p, x, in.var)));
        break;
      case Op::var_pow4:
        st.push_back(fourth(load(p, x, in.var)));
        break;
      case Op::add:
        binary([](const T& a, const T& b) { return a + b; });
        break;
      case Op::sub:
        binary([](const T& a, const T& b) { return a - b; });
        break;
      case Op::mul:
        binary([](const T& a, const T& b) { return a * b; });
        break;
      case Op::div:
        binary([](const T& a, const T& b) { return a / b; });
        break;
      case Op::pow:
        binary([](const T& a, const T& b) { return power(a, b); });
        break;
      case Op::less:
        binary([](const T& a, const T& b) { return R::less(a, b); });
        break;
      case Op::less_equal:
        binary([](const T& a, const T& b) { return R::less_equal(a, b); });
        break;
      case Op::greater:
        binary([](const T& a, const T& b) { return R::greater(a, b); });
        break;
      case Op::greater_equal:
        binary([](const T& a, const T& b) { return R::greater_equal(a, b); });
        break;
      case Op::logical_and:
        binary([](const T& a, const T& b) { return R::conjunction(a, b); });
        break;
      case Op::logical_or:
        binary([](const T& a, const T& b) { return R::disjunction(a, b); });
        break;
      case Op::negate:
        st.back() = -st.back();
        break;
      case Op::call: {
        const std::size_t first = st.size() - in.argc;
        T r = R::apply(in.fn, std::span<const T>(st.data() + first, in.argc));
        st.resize(first + 1);
        st.back() = r;
        break;
      }
    }
  }
  return st.back();
}

template <class T>
T sum_of(std::span<const T> a) {
  T r(0.0);
  for (const T& v : a)
    r = r + v;
  return r;
}

}  // namespace

double call(Fn fn, std::span<const double> a) {
  if (a.empty()) return kNaN;
  const double x = a[0];
  switch (fn) {
    case Fn::sin:
      return std::sin(x);
    case Fn::cos:
      return std::cos(x);
    case Fn::tan:
      return std::tan(x);
    case Fn::asin:
      return std::asin(x);
    case Fn::acos:
      return std::acos(x);
    case Fn::atan:
      return std::atan(x);
    case Fn::sinh:
      return std::sinh(x);
    case Fn::cosh:
      return std::cosh(x);
    case Fn::tanh:
      return std::tanh(x);
    case Fn::asinh:
      return std::asinh(x);
    case Fn::acosh:
      return std::acosh(x);
    case Fn::atanh:
      return std::atanh(x);
    case Fn::exp:
      return std::exp(x);
    case Fn::ln:
      return std::log(x);
    case Fn::log2:
      return std::log2(x);
    case Fn::log10:
      return std::log10(x);
    case Fn::sqrt:
      return std::sqrt(x);
    case Fn::abs:
      return std::fabs(x);
    case Fn::sign:
      return std::isnan(x) ? x : x < 0 ? -1.0 : x > 0 ? 1.0 : 0.0;
    case Fn::rint:
      return std::floor(x + 0.5);
    case Fn::atan2:
      return a.size() == 2 ? std::atan2(x, a[1]) : kNaN;
    case Fn::min: {
      double r = x;
      for (double v : a)
        r = real_min(r, v);
      return r;
    }
    case Fn::max: {
      double r = x;
      for (double v : a)
        r = real_max(r, v);
      return r;
    }
    case Fn::sum:
      return sum_of(a);
    case Fn::avg:
      return sum_of(a) / static_cast<double>(a.size());
  }
  return kNaN;
}

Enclosure call(Fn fn, std::span<const Enclosure> a) {
  if (a.empty()) return Enclosure::undefined();
  const Enclosure& x = a[0];
  switch (fn) {
    case Fn::sin:
      return sin(x);
    case Fn::cos:
      return cos(x);
    case Fn::tan:
      return tan(x);
    case Fn::asin:
      return asin(x);
    case Fn::acos:
      return acos(x);
    case Fn::atan:
      return atan(x);
    case Fn::sinh:
      return sinh(x);
    case Fn::cosh:
      return cosh(x);
    case Fn::tanh:
      return tanh(x);
    case Fn::asinh:
      return asinh(x);
    case Fn::acosh:
      return acosh(x);
    case Fn::atanh:
      return atanh(x);
    case Fn::exp:
      return exp(x);
    case Fn::ln:
      return log(x);
    case Fn::log2:
      return log2(x);
    case Fn::log10:
      return log10(x);
    case Fn::sqrt:
      return sqrt(x);
    case Fn::abs:
      return abs(x);
    case Fn::sign:
      return sign(x);
    case Fn::rint:
      return rint(x);
    case Fn::atan2:
      return a.size() == 2 ? atan2(x, a[1]) : Enclosure::undefined();
    case Fn::min: {
      Enclosure r = x;
      for (const Enclosure& v : a)
        r = min(r, v);
      return r;
    }
    case Fn::max: {
      Enclosure r = x;
      for (const Enclosure& v : a)
        r = max(r, v);
      return r;
    }
    case Fn::sum:
      return sum_of(a);
    case Fn::avg:
      return sum_of(a) / Enclosure(static_cast<double>(a.size()));
  }
  return Enclosure::undefined();
}

double evaluate(const Program& p, std::span<const double> x) {
  return run<GForm, double>(p, x);
}
Enclosure evaluate(const Program& p, std::span<const Enclosure> x) {
  return run<GForm, Enclosure>(p, x);
}

double muparser_value(const Program& p, std::span<const double> x) {
  return run<Muparser, double>(p, x);
}

}  // namespace intervote::nlopt::detail
