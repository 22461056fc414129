// Expression: a shared, immutable detail::Tree (expression_tree.hpp) and the text it came from.

#include "intervote/nlopt/expression.hpp"

#include "box_parts.hpp"
#include "expression_tree.hpp"

namespace intervote::nlopt {

Expression::Expression(const Domain& d, std::string_view text, const std::string& field)
    : tree_(std::make_shared<const detail::Tree>(detail::parse(d, text, field))), text_(text) {}

bool Expression::is_predicate() const {
  return tree_->predicate;
}

const std::vector<std::size_t>& Expression::variables() const {
  return tree_->variables;
}

std::size_t Expression::size() const {
  return tree_->nodes.size();
}

const detail::Tree& Expression::tree() const {
  return *tree_;
}

double Expression::value(std::span<const double> x) const {
  return detail::muparser_value(*tree_, x);  // NaN for another size
}

double Expression::evaluate(std::span<const double> x) const {
  return detail::evaluate(*tree_, x);
}

Enclosure Expression::evaluate(std::span<const Enclosure> x) const {
  return detail::enclose(*tree_, x);  // undefined for another size
}

Enclosure Expression::enclose(const Box& b) const {
  if (b.size() != tree_->domain.size()) return Enclosure::undefined();
  Enclosure r = Enclosure::undefined();
  bool first = true;
  detail::for_each_part(tree_->domain, b, tree_->variables, [&](std::span<const Enclosure> part) {
    const Enclosure e = detail::enclose(*tree_, part);
    r = first ? e : hull(r, e);
    first = false;
    return true;
  });
  return r;
}

}  // namespace intervote::nlopt
