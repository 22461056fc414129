#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <gmpxx.h>

namespace CGAL {
template <class NT>
class Quadratic_program;
}

namespace intervote::linear::detail {

// A small linear program over bounded variables, every number a double: rows `r x <= s` (or
// `r x = s`) and lo <= x <= hi. Solved exactly (CGAL's solver on an exact number type), so an
// answer never depends on rounding.
class Program {
 public:
  explicit Program(std::size_t vars) : vars_(vars), lo_(vars), hi_(vars) {}

  std::size_t vars() const { return vars_; }
  void bound(std::size_t var, double lo, double hi) {
    lo_[var] = lo;
    hi_[var] = hi;
  }
  // Appends a row; `coefficients` holds one value per variable.
  void row(std::span<const double> coefficients, double rhs, bool equal = false);

  // Whether some x satisfies every row and bound.
  bool feasible() const;
  // The exact optimum of c x (max when `maximise`, else min), or nullopt when infeasible.
  std::optional<mpq_class> optimum(std::span<const double> c, bool maximise) const;
  // A point where c x is optimal (a vertex), nullopt when infeasible.
  std::optional<std::vector<mpq_class>> solution(std::span<const double> c, bool maximise) const;

 private:
  // The rows, bounds and objective c (negated to maximise) into CGAL's program.
  void fill(CGAL::Quadratic_program<double>& lp, std::span<const double> c, bool maximise) const;

  std::size_t vars_;
  std::vector<double> lo_, hi_;
  std::vector<double> rows_;  // row-major, vars_ values a row
  std::vector<double> rhs_;
  std::vector<char> equal_;
};

// The tight double bracket of an exact value: lo == hi when it is a double, else the two
// adjacent doubles around it.
struct Bracket {
  double lo, hi;
};
Bracket bracket(const mpq_class& q);

// The exact sign of sum(a[i] * x[i]) - b, every number a double (a filter first, exact
// rational arithmetic when it cannot tell).
int affine_sign(std::span<const double> a, std::span<const double> x, double b);

}  // namespace intervote::linear::detail
