#include "exact_lp.hpp"

#include "exact_sign.hpp"

#include <cmath>
#include <limits>

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

namespace intervote::linear::detail {

namespace {

using Exact = CGAL::Gmpzf;  // exact for sums and products of doubles

mpq_class to_mpq(const Exact& f) {
  mpq_class q{mpz_class(f.man())};
  const long e = f.exp();
  if (e > 0) mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
  if (e < 0) mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
  return q;
}

// The solution's point, exactly.
template <class Solution>
std::vector<mpq_class> values(const Solution& s) {
  std::vector<mpq_class> x;
  for (auto it = s.variable_values_begin(); it != s.variable_values_end(); ++it)
    x.push_back(to_mpq(it->numerator()) / to_mpq(it->denominator()));
  return x;
}

}  // namespace

void Program::row(std::span<const double> coefficients, double rhs, bool equal) {
  rows_.insert(rows_.end(), coefficients.begin(), coefficients.end());
  rhs_.push_back(rhs);
  equal_.push_back(equal ? 1 : 0);
}

void Program::fill(CGAL::Quadratic_program<double>& lp, std::span<const double> c,
                   bool maximise) const {
  for (std::size_t j = 0; j < vars_; ++j) {
    const int col = static_cast<int>(j);
    lp.set_l(col, true, lo_[j]);
    lp.set_u(col, true, hi_[j]);
  }
  for (std::size_t i = 0; i < rhs_.size(); ++i) {
    const int r = static_cast<int>(i);
    for (std::size_t j = 0; j < vars_; ++j)
      if (const double v = rows_[i * vars_ + j]; v != 0) lp.set_a(static_cast<int>(j), r, v);
    lp.set_b(r, rhs_[i]);
    if (equal_[i]) lp.set_r(r, CGAL::EQUAL);
  }
  // The solver minimises.
  for (std::size_t j = 0; j < c.size(); ++j)
    if (c[j] != 0) lp.set_c(static_cast<int>(j), maximise ? -c[j] : c[j]);
}

std::optional<std::vector<mpq_class>> Program::solution(std::span<const double> c,
                                                        bool maximise) const {
  CGAL::Quadratic_program<double> lp(CGAL::SMALLER, true, 0, true, 0);
  fill(lp, c, maximise);
  const auto s = CGAL::solve_linear_program(lp, Exact());
  if (s.is_infeasible()) return std::nullopt;
  return values(s);
}

std::optional<mpq_class> Program::optimum(std::span<const double> c, bool maximise) const {
  CGAL::Quadratic_program<double> lp(CGAL::SMALLER, true, 0, true, 0);
  fill(lp, c, maximise);
  const auto s = CGAL::solve_linear_program(lp, Exact());
  if (s.is_infeasible()) return std::nullopt;
  // Bounded variables: an LP that is feasible has an optimum.
  const auto v = s.objective_value();
  mpq_class q = to_mpq(v.numerator()) / to_mpq(v.denominator());
  if (maximise) q = -q;
  return q;
}

bool Program::feasible() const {
  return optimum({}, false).has_value();
}

Bracket bracket(const mpq_class& q) {
  const double d = q.get_d();  // rounds toward zero
  const int c = cmp(q, mpq_class(d));
  if (c == 0) return {d, d};
  const double inf = std::numeric_limits<double>::infinity();
  return c > 0 ? Bracket{d, std::nextafter(d, inf)} : Bracket{std::nextafter(d, -inf), d};
}

int affine_sign(std::span<const double> a, std::span<const double> x, double b) {
  // Filter: the sum in double and a bound on its rounding error (each product and addition
  // errs by at most half an ulp of its magnitude; (n + 2) u |terms| is generous).
  double s = -b, mag = std::fabs(b);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double t = a[i] * x[i];
    s += t;
    mag += std::fabs(t);
  }
  const double u = std::numeric_limits<double>::epsilon();
  const double err = static_cast<double>(a.size() + 2) * u * mag;
  if (std::isfinite(mag) && std::fabs(s) > err && mag > std::numeric_limits<double>::min() * 1e20)
    return s > 0 ? 1 : -1;
  bool tame_all = tame(b);
  for (std::size_t i = 0; i < a.size(); ++i)
    tame_all = tame_all && tame(a[i]) && tame(x[i]);
  if (tame_all) {
    // Each product exactly two doubles, the sum's sign exactly.
    boost::container::small_vector<double, 17> t;
    t.push_back(-b);
    for (std::size_t i = 0; i < a.size(); ++i) {
      double hi, lo;
      two_product(a[i], x[i], hi, lo);
      t.push_back(hi);
      t.push_back(lo);
    }
    return sum_sign(std::span<const double>(t.data(), t.size()));
  }
  mpq_class e(-b);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != 0) e += mpq_class(a[i]) * mpq_class(x[i]);
  return sgn(e);
}

}  // namespace intervote::linear::detail
