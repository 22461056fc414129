#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/geometry/box.hpp"
#include "intervote/geometry/domain.hpp"
#include "intervote/nlopt/enclosure.hpp"

namespace intervote::nlopt {

namespace detail {
struct Program;
}

// A formula over the action's components, e.g. "speed * tan(heading * _pi / 180) < 10".
//
// Syntax: muparser's (Debian's libmuparser-dev 2.3.3 parses it): numbers, the components by
// name, _pi and _e, + - * / ^ (right-associative), unary - and +, parentheses, the functions
// sin cos tan asin acos atan atan2 sinh cosh tanh asinh acosh atanh exp ln log (natural)
// log2 log10 sqrt abs sign rint (round half up) min max sum avg (one or more arguments),
// comparisons < <= > >= and the logical && || (|| binds weaker). A formula is either numeric
// or a predicate: comparisons may only be combined with && and ||, and ==, !=, ?: and
// assignments are refused (a restriction needs a closed g(x) <= 0 form).
//
// The parser is used once, to compile the formula into an immutable instruction list (muparser's
// optimised bytecode: constant subexpressions are folded in double precision). Evaluating
// never touches the parser, allocates nothing for formulas of up to 16 stack entries, and is
// safe from any number of threads; copies share the instruction list.
//
// Semantics. A predicate is read in g(x) <= 0 form: a < b and a <= b as a - b, a > b and a >= b
// as b - a, && as Kleene's conjunction and || as its disjunction of the two sides' g (see
// both/either in enclosure.hpp). Strict and non-strict comparisons are alike: the set is the
// closure {g <= 0}. A point where g is NaN (sqrt of a negative, 0/0, a comparison of an
// undefined value not settled by the other side of && or ||) is undefined. Box evaluation
// encloses the exact real value of the compiled formula; point evaluation is its double
// rounding, so the two can disagree only for points within rounding of the boundary g = 0.
// A circular component is read at its representative in [min, max): points are wrapped, and an
// arc through the seam is evaluated as its two ranges (see enclose()).
class Expression {
 public:
  // Compiles `text` with variables named as d's components. Throws InputError on `field`
  // naming the problem (a syntax error with its position, an unknown variable by name, an
  // unsupported construct).
  Expression(const Domain& d, std::string_view text, const std::string& field = "expression");

  const std::string& text() const { return text_; }
  bool is_predicate() const;
  // The components the formula reads (indices into the domain, ascending).
  const std::vector<std::size_t>& variables() const;
  // Instructions in the compiled list.
  std::size_t size() const;

  // x holds one value per domain component, in domain order (another size gives NaN, or an
  // undefined enclosure).
  // As muparser evaluates it: a predicate gives 1 or 0 (strict comparisons strict).
  double value(std::span<const double> x) const;
  // The numeric value, or g of a predicate (g <= 0 where it holds); NaN where undefined.
  double evaluate(std::span<const double> x) const;
  // The same over plain ranges of representatives (one enclosure per component).
  Enclosure evaluate(std::span<const Enclosure> x) const;
  // Over a box of the domain (arcs through the seam split into their ranges, results joined).
  Enclosure enclose(const Box& b) const;

 private:
  std::shared_ptr<const detail::Program> program_;
  std::string text_;
};

}  // namespace intervote::nlopt
