#include "intervote/nlopt/expression.hpp"

#include <limits>

#include "box_parts.hpp"
#include "program.hpp"

namespace intervote::nlopt {

Expression::Expression(const Domain& d, std::string_view text, const std::string& field)
    : program_(std::make_shared<const detail::Program>(detail::compile(d, text, field))),
      text_(text) {}

bool Expression::is_predicate() const {
  return program_->predicate;
}

const std::vector<std::size_t>& Expression::variables() const {
  return program_->variables;
}

std::size_t Expression::size() const {
  return program_->code.size();
}

double Expression::value(std::span<const double> x) const {
  if (x.size() != program_->domain.size()) return std::numeric_limits<double>::quiet_NaN();
  return detail::muparser_value(*program_, x);
}

double Expression::evaluate(std::span<const double> x) const {
  if (x.size() != program_->domain.size()) return std::numeric_limits<double>::quiet_NaN();
  return detail::evaluate(*program_, x);
}

Enclosure Expression::evaluate(std::span<const Enclosure> x) const {
  if (x.size() != program_->domain.size()) return Enclosure::undefined();
  return detail::evaluate(*program_, x);
}

Enclosure Expression::enclose(const Box& b) const {
  if (b.size() != program_->domain.size()) return Enclosure::undefined();
  Enclosure r = Enclosure::undefined();
  bool first = true;
  detail::for_each_part(program_->domain, b, program_->variables,
                        [&](std::span<const Enclosure> part) {
                          const Enclosure e = detail::evaluate(*program_, part);
                          r = first ? e : hull(r, e);
                          first = false;
                          return true;
                        });
  return r;
}

}  // namespace intervote::nlopt
