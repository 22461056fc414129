#pragma once

// The instruction list an Expression evaluates: muparser's optimised bytecode, copied once into
// our own immutable form (so evaluation needs no parser, allocates nothing and is re-entrant).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/geometry/domain.hpp"
#include "intervote/nlopt/enclosure.hpp"

namespace intervote::nlopt::detail {

enum class Op : std::uint8_t {
  constant,  // push a
  var,       // push x[var]
  var_mul,   // push x[var] * a + b (muparser's fused form of linear terms)
  var_pow2,  // push x[var]^2, ^3, ^4
  var_pow3,
  var_pow4,
  add,
  sub,
  mul,
  div,
  pow,
  less,  // comparisons: a truth value; in g <= 0 form a - b or b - a
  less_equal,
  greater,
  greater_equal,
  logical_and,
  logical_or,
  negate,
  call,  // a function of `argc` arguments
};

// The functions an expression may call: muparser's default set, implemented by us.
enum class Fn : std::uint8_t {
  sin,
  cos,
  tan,
  asin,
  acos,
  atan,
  sinh,
  cosh,
  tanh,
  asinh,
  acosh,
  atanh,
  exp,
  ln,
  log2,
  log10,
  sqrt,
  abs,
  sign,
  rint,
  atan2,
  min,
  max,
  sum,
  avg,
};

struct FunctionInfo {
  const char* name;
  Fn fn;
  int arity;  // -1: one or more arguments
};
std::span<const FunctionInfo> functions();

struct Instr {
  Op op = Op::constant;
  Fn fn = Fn::sin;
  std::uint32_t argc = 0;
  std::uint32_t var = 0;  // component index
  double a = 0.0;
  double b = 0.0;
};

struct Program {
  Domain domain;                       // the components variables refer to
  std::vector<Instr> code;             // postfix order
  std::vector<std::size_t> variables;  // components read, ascending
  bool predicate = false;              // the result is a truth value
  std::size_t stack = 0;               // deepest stack the code needs
};

// Parses and compiles `text`; throws InputError on `field` (syntax, unknown variable,
// unsupported construct).
Program compile(const Domain& domain, std::string_view text, const std::string& field);

// One function at a point (the definitions muparser's constant folding also calls).
double call(Fn fn, std::span<const double> args);
Enclosure call(Fn fn, std::span<const Enclosure> args);

// muparser's semantics: comparisons give 0 or 1, && and || test for non-zero.
double muparser_value(const Program& p, std::span<const double> x);
// The value of a numeric expression, or g of a predicate (g <= 0 where it holds, NaN where
// undefined). Circular components of a point are wrapped onto [min, max); enclosures are taken
// as they are.
double evaluate(const Program& p, std::span<const double> x);
Enclosure evaluate(const Program& p, std::span<const Enclosure> x);

}  // namespace intervote::nlopt::detail
