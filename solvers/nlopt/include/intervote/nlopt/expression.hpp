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
struct Tree;
}

// A formula over the action's components, e.g. "speed * tan(heading * _pi / 180) < 10".
//
// Syntax (parsed by intervote itself: the language of muparser's default parser, which the
// tests take as the reference, plus two additions below): numbers (1, 2.5, .5, 1e-3), the
// components by name, _pi and _e, + - * / ^ (right-associative; -x^2 is -(x^2)), unary - and +,
// parentheses, the functions sin cos tan asin acos atan atan2 sinh cosh tanh asinh acosh atanh exp
// ln log (natural) log2 log10 sqrt abs sign rint (round half up) min max sum avg (one or more
// arguments), comparisons < <= > >= and the logical && || (|| binds weaker). A formula is either
// numeric or a predicate: comparisons may only be combined with && and ||, and ==, !=, ?: and
// assignments are refused (a restriction needs a closed g(x) <= 0 form). The additions:
//   - !p negates a predicate p (write !(x < 1); !x is an error): the closure of the
//     complement, so !(a < b) is a >= b;
//   - angdiff(a, b), the signed shortest difference a - b on the circle of a, in (-P/2, P/2];
//     its first argument must be a circular component by name, which gives the period
//     P = max - min (abs(angdiff(heading, 90)) < 10, angdiff(heading, wind)).
//
// The formula is parsed once into an immutable expression tree; constant subexpressions are
// folded in double precision (2 * _pi / 180 is one number). No parser library is linked, so no
// release of one can change what a formula means. Parsing and evaluation share no state:
// both are safe from any number of threads; evaluation allocates nothing for trees of up to 32
// nodes; copies share the tree.
//
// Semantics. A predicate is read in g(x) <= 0 form: a < b and a <= b as a - b, a > b and a >= b
// as b - a, && as Kleene's conjunction and || as its disjunction of the two sides' g (see
// both/either in enclosure.hpp), !p as -g. Strict and non-strict comparisons are alike: the set
// is the closure {g <= 0}. A point where g is NaN (sqrt of a negative, 0/0, a comparison of an
// undefined value not settled by the other side of && or ||) is undefined. Box evaluation
// encloses the exact real value of the parsed formula; point evaluation is its double
// rounding, so the two can disagree only for points within rounding of the boundary g = 0.
// A circular component is read at its representative in [min, max): points are wrapped, and an
// arc through the seam is evaluated as its two ranges (see enclose()).
class Expression {
 public:
  // Parses `text` with variables named as d's components. Throws InputError on `field` naming
  // the problem and its position ("... at column 7", 1-based): a syntax error, an unknown
  // variable (with the list of components) or function, an unsupported construct.
  Expression(const Domain& d, std::string_view text, const std::string& field = "expression");

  const std::string& text() const { return text_; }
  bool is_predicate() const;
  // The components the formula reads (indices into the domain, ascending).
  const std::vector<std::size_t>& variables() const;
  // Nodes in the expression tree (after constant folding): x * 2 + 1 has five, sin(_pi) one.
  std::size_t size() const;

  // x holds one value per domain component, in domain order (another size gives NaN, or an
  // undefined enclosure).
  // The value in muparser's reading (its Eval gives the same but for rounding and its less
  // accurate asinh, acosh, atanh and log2; the tests compare): a predicate gives 1 or 0 (strict
  // comparisons strict), min and max skip a NaN that is not their first argument. Unlike
  // muparser's, sign of NaN is NaN.
  double value(std::span<const double> x) const;
  // The numeric value, or g of a predicate (g <= 0 where it holds); NaN where undefined.
  double evaluate(std::span<const double> x) const;
  // The same over plain ranges of representatives (one enclosure per component).
  Enclosure evaluate(std::span<const Enclosure> x) const;
  // Over a box of the domain (arcs through the seam split into their ranges, results joined).
  Enclosure enclose(const Box& b) const;

  // Internal: the parsed tree, for intervote::nlopt's own contractors (detail::Tree is private
  // to the library, declared in its src/expression_tree.hpp).
  const detail::Tree& tree() const;

 private:
  std::shared_ptr<const detail::Tree> tree_;
  std::string text_;
};

}  // namespace intervote::nlopt
