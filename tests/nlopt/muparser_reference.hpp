#pragma once

// muparser itself, the reference the predicate language is tested against (intervote::nlopt
// does not link it): a mu::Parser over the domain's components, with accurate constants (its
// own _pi is 3.141592653589 when built with GCC) and otherwise its default functions.

#include <algorithm>
#include <cstddef>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include <muParser.h>

#include "intervote/geometry/domain.hpp"

namespace nltest {

class MuparserReference {
 public:
  MuparserReference(const intervote::Domain& d, const std::string& text) : slots_(d.size()) {
    p_.DefineConst("_pi", std::numbers::pi);
    p_.DefineConst("_e", std::numbers::e);
    for (std::size_t i = 0; i < d.size(); ++i)
      p_.DefineVar(d[i].name, &slots_[i]);
    p_.SetExpr(text);
    // The names the text uses, as the token reader met them (before muparser's optimiser).
    for (const auto& [name, ptr] : p_.GetUsedVar())
      variables_.push_back(static_cast<std::size_t>(ptr - slots_.data()));
    std::sort(variables_.begin(), variables_.end());
  }
  // muparser keeps pointers to the slots.
  MuparserReference(const MuparserReference&) = delete;
  MuparserReference& operator=(const MuparserReference&) = delete;

  // mu::Parser::Eval at x (one value per component, taken as it is: no wrapping).
  double eval(std::span<const double> x) {
    std::copy(x.begin(), x.end(), slots_.begin());
    return p_.Eval();
  }
  // The components the text names, ascending.
  const std::vector<std::size_t>& variables() const { return variables_; }

 private:
  std::vector<double> slots_;
  std::vector<std::size_t> variables_;
  mu::Parser p_;
};

}  // namespace nltest
