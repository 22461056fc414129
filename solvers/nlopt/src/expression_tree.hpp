#pragma once

// The predicate language as an expression tree: our own parser of the language documented in
// intervote/nlopt/expression.hpp (Expression holds a Tree and evaluates through the functions
// below), point evaluation in double, forward evaluation over boxes with outward rounding, and
// the forward–backward contractor (HC4Revise) over it (contract.cpp), which PredicateRestriction
// does not call yet.
//
// The two additions to muparser's language (documented in expression.hpp too):
//   - `!p` negates a predicate p (write !(x < 1); `!x` is an error): the closure of the
//     complement, so !(a < b) is a >= b and !(a <= b) is a > b, alike in closure semantics;
//   - angdiff(a, b), the signed shortest difference a - b on the circle of a, in (-P/2, P/2].
//     Its first argument must be a circular component by name: the component gives the period
//     P = max - min (angdiff(heading, 90), angdiff(heading, wind)); b is any number.
// Constant subexpressions are folded in double precision, as muparser does; sum and avg are
// read as chains of +, min and max of several arguments as chains of binary min / max.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/detail/small_vector.hpp"

#include "intervote/geometry/box.hpp"
#include "intervote/geometry/domain.hpp"
#include "intervote/nlopt/enclosure.hpp"
#include "outward_interval.hpp"

namespace intervote::nlopt::detail {

enum class TreeOp : std::uint8_t {
  constant,
  variable,
  negate,
  add,
  sub,
  mul,
  div,
  pow,
  // functions of one argument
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
  // of two
  atan2,
  min,
  max,
  angdiff,
  // predicates: comparisons of two numbers, logic of predicates
  less,
  less_equal,
  greater,
  greater_equal,
  logical_and,
  logical_or,
  logical_not,
};

inline bool is_comparison(TreeOp op) {
  return op >= TreeOp::less && op <= TreeOp::greater_equal;
}
inline bool is_logic(TreeOp op) {
  return op >= TreeOp::logical_and;
}

struct Node {
  TreeOp op = TreeOp::constant;
  std::uint32_t left = 0;    // first argument (index of a node before this one)
  std::uint32_t right = 0;   // second argument of a binary node
  std::uint32_t first = 0;   // the subtree is nodes [first, this node] (postfix order)
  std::uint32_t var = 0;     // component of a variable, or of angdiff's first argument
  double value = 0.0;        // a constant; angdiff's period
  std::uint32_t column = 0;  // position in the text (0-based), for messages
};

// An immutable tree in postfix order: every node's arguments come before it, the root is last.
struct Tree {
  Domain domain;
  std::vector<Node> nodes;
  std::vector<std::size_t> variables;  // components read, ascending
  bool predicate = false;              // the root is a comparison or logic

  const Node& root() const { return nodes.back(); }
};

// Parses `text` with variables named as d's components. Throws InputError on `field` naming
// the problem and its position ("... at column 7", 1-based).
Tree parse(const Domain& d, std::string_view text, const std::string& field);

// One numeric operation in double (what point evaluation and constant folding compute).
double apply(TreeOp op, double a, double b);

// ---- Point evaluation (x: one value per component; circular ones are wrapped onto [min, max)).

// muparser's value: a predicate gives 1 or 0 (as mu::Parser::Eval),
// a number its value.
double muparser_value(const Tree& t, std::span<const double> x);
// The number, or g of a predicate in g <= 0 form with Kleene's && and || (NaN where undefined),
// as Expression::evaluate.
double evaluate(const Tree& t, std::span<const double> x);
// A predicate in three-valued logic, in real-number semantics: a comparison with an undefined
// or infinite operand is undefined; && and || are Kleene's, ! swaps true and false.
enum class Truth : std::uint8_t { no, yes, undefined };
Truth holds(const Tree& t, std::span<const double> x);

// ---- Box evaluation.

// One node over its arguments' enclosures (a comparison as its g, logic as both / either, !
// as -g); angdiff's forward evaluation (period P, result within [-P/2, P/2]).
Enclosure forward(const Node& n, const Enclosure& a, const Enclosure& b);
Enclosure angdiff(const Enclosure& a, const Enclosure& b, double period);

// The g <= 0 form (or the number) over plain ranges of representatives, outward rounded, as
// Expression::evaluate over enclosures.
Enclosure enclose(const Tree& t, std::span<const Enclosure> x);

// ---- Contraction (contract.cpp).

// A box as plain closed ranges of representatives, one per domain component, as detail::Interval
// (Boost, outward rounded; not intervote::Interval). An arc through the seam is two boxes, and
// on a circular component the value max stands for the limit from below, not for the point min
// (the seam's point is the range [min, min] of its own box). A range with lo > hi, or a NaN
// bound, is empty.
using Ranges = boost::container::small_vector<Interval, 4>;

// Which set a contractor keeps: the points where the predicate holds, or where its negation
// holds (the complement's closure). A point where the predicate is undefined (sqrt of a
// negative, a pole of tan) belongs to neither, and both may remove it.
enum class Side : std::uint8_t { set, complement };

// One HC4Revise pass of the predicate over `box`, in place: afterwards `box` is a sub-box that
// holds every point of the old box where the predicate (side set) or its negation (side
// complement) holds in real arithmetic. Comparisons are contracted by a forward evaluation
// (outward rounded) and a backward projection through their operands; && contracts with each
// side in turn, || takes the hull of the sides' contractions, ! contracts the other side.
// A predicate whose atoms compare one component with a constant contracts exactly to the box
// algebra's answer (the hull for ||): bounds are selected, never computed. Strict and
// non-strict comparisons are alike (closures). Where a projection's exact answer is several
// ranges (x^2 >= 4, |x| >= 1, sin x >= 0.5), the argument keeps the hull of those that meet its
// range ([-1, 5] gives [2, 5], [-5, 5] all of it), as HC4Revise does; abs(angdiff(..)) is
// projected range by range onto angdiff's own arguments, so that its complement on [0, 360]
// contracts to [10, 350]. Returns false when the box is empty (then every range of `box` is
// empty). A numeric tree contracts nothing.
bool contract(const Tree& t, std::span<Interval> box, Side side = Side::set);
// Repeats contract() until no range shrinks by more than `ratio` of its width (at most `passes`).
bool contract_fixpoint(const Tree& t, std::span<Interval> box, Side side = Side::set,
                       double ratio = 0.01, int passes = 16);

// The same over a box of the tree's domain. A predicate reads a circular component at its
// representative in [min, max), so an arc through the seam (or ending at it) of a component
// the tree reads is contracted as its ranges of representatives ([350, 10] as [350, 360] and
// [0, 10]; [300, 360] as [300, 360] and the point 0) and joined again as the sub-arc of the box
// from the first kept point to the last: `abs(angdiff(heading, 0)) < 10` on [300, 20] gives
// [350, 10]. Over each range the bounds are those of the line [min, max], so `heading >= 10 &&
// heading <= 350` gives [10, 350] as the box [10, 350] would. False when the box is empty (the
// box is then left as it was).
bool contract(const Tree& t, Box& box, Side side = Side::set);
// The same without joining: the contracted box of each range combination that is not empty is
// appended to `out` (at most 2^k boxes for k split arcs; [350, 10] gives [350, 360] and [0, 10]),
// so that parts on both sides of the seam can stay separate pieces. False when none is left.
bool contract_parts(const Tree& t, const Box& box, Side side, BoxList& out);

// The same keeping a disjunction's branches apart: boxes whose union holds every point of `box`
// where the predicate (or its negation) holds, appended to `out`. `a || b` gives the contraction
// by a and the one by b, `a && b` contracts each box of a by b; past `cap` boxes from one
// disjunction, their hull. A predicate whose atoms bound single components gives exactly the box
// algebra's parts: forbidding `c0 >= 7.08 && c0 <= 7.26` keeps [.., 7.08] and [7.26, ..] apart,
// whatever the gap's width. False when none is left.
bool contract_union(const Tree& t, const Box& box, Side side, BoxList& out, std::size_t cap = 8);

// A separator: the set's contraction (outer) and the complement's (inner) of one box. What the
// set's contraction removed is proved outside the set; what the complement's removed holds no
// point of the complement (inside the set where the predicate is defined: check with enclose()
// that it is, since undefined points belong to neither side).
struct Separation {
  Box outer;  // holds every point of the set in the box
  Box inner;  // holds every point of the complement in the box
  bool outer_empty = false;
  bool inner_empty = false;
};
Separation separate(const Tree& t, const Box& box);

}  // namespace intervote::nlopt::detail
