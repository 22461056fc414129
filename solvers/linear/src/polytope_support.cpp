#include "polytope_support.hpp"

#include <algorithm>
#include <cmath>

namespace intervote::linear::detail {

std::vector<std::size_t> merge(const std::vector<std::size_t>& a,
                               const std::vector<std::size_t>& b) {
  std::vector<std::size_t> out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

Matrix widen(const Polytope& p, const std::vector<std::size_t>& over) {
  if (over == p.over) return p.a;
  Matrix out = Matrix::Zero(p.a.rows(), static_cast<Eigen::Index>(over.size()));
  std::size_t k = 0;
  for (std::size_t j = 0; j < over.size() && k < p.over.size(); ++j)
    if (over[j] == p.over[k])
      out.col(static_cast<Eigen::Index>(j)) = p.a.col(static_cast<Eigen::Index>(k++));
  return out;
}

void add_facets(Polytope& p, const Polytope& q) {
  if (q.facets() == 0) return;
  const std::vector<std::size_t> over = merge(p.over, q.over);
  Matrix a(p.a.rows() + q.a.rows(), static_cast<Eigen::Index>(over.size()));
  a.topRows(p.a.rows()) = widen(p, over);
  a.bottomRows(q.a.rows()) = widen(q, over);
  Vector b(p.b.size() + q.b.size());
  b << p.b, q.b;
  p.over = over;
  p.a = std::move(a);
  p.b = std::move(b);
}

void add_facet(Polytope& p, std::span<const double> a, double b) {
  const Eigen::Index n = p.a.rows();
  p.a.conservativeResize(n + 1, static_cast<Eigen::Index>(p.over.size()));
  for (std::size_t j = 0; j < p.over.size(); ++j)
    p.a(n, static_cast<Eigen::Index>(j)) = a[j];
  p.b.conservativeResize(n + 1);
  p.b(n) = b;
}

void band_parts(const Domain& d, const Polytope& p, const std::vector<std::size_t>& comps,
                PolytopeList& out) {
  for (std::size_t c : comps) {
    const Interval v = p.box[c];
    if (!d[c].circular || v.lo <= v.hi) continue;
    // An arc through the seam: its part up to max, then its part from min.
    Polytope high = p, low = p;
    high.box[c] = {v.lo, d[c].max};
    low.box[c] = {d[c].min, v.hi};
    band_parts(d, high, comps, out);
    band_parts(d, low, comps, out);
    return;
  }
  out.push_back(p);
}

namespace {

// The box's corner where the facet is least (lowest) or greatest.
void corner(const Polytope& p, std::span<const double> row, bool greatest, std::vector<double>& v) {
  v.resize(row.size());
  for (std::size_t j = 0; j < row.size(); ++j) {
    const Interval& iv = p.box[p.over[j]];
    v[j] = (row[j] > 0) == greatest ? iv.hi : iv.lo;
  }
}

}  // namespace

}  // namespace intervote::linear::detail

namespace intervote::linear {

using detail::affine_sign;
using detail::corner;
using detail::facet;

bool simplify(const Domain& d, Polytope& p) {
  (void)d;
  if (p.facets() == 0) return true;
  std::vector<double> v;
  std::vector<char> keep(p.facets(), 1);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < p.facets(); ++i) {
      if (!keep[i]) continue;
      const auto row = facet(p, i);
      const double b = p.b(static_cast<Eigen::Index>(i));
      corner(p, row, false, v);
      if (affine_sign(row, v, b) > 0) return false;
      corner(p, row, true, v);
      if (affine_sign(row, v, b) <= 0) {
        keep[i] = 0;
        continue;
      }
      std::size_t nonzero = 0, at = 0;
      for (std::size_t j = 0; j < row.size(); ++j)
        if (row[j] != 0) ++nonzero, at = j;
      if (nonzero != 1) continue;
      // One component: a bound a x <= b, folded into the box when b / a is exactly a double
      // (the facet neither excludes the box nor is redundant, so the bound lies inside it).
      const double a = row[at], q = b / a;
      if (!std::isfinite(q) || std::fma(a, q, -b) != 0) continue;
      Interval& iv = p.box[p.over[at]];
      if (a > 0)
        iv.hi = std::min(iv.hi, q);
      else
        iv.lo = std::max(iv.lo, q);
      keep[i] = 0;
      changed = true;
    }
  }
  // Keep the remaining facets and the components they use.
  std::vector<std::size_t> rows, cols;
  for (std::size_t i = 0; i < p.facets(); ++i)
    if (keep[i]) rows.push_back(i);
  for (std::size_t j = 0; j < p.over.size(); ++j)
    for (std::size_t i : rows)
      if (p.a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) != 0) {
        cols.push_back(j);
        break;
      }
  if (rows.size() == p.facets() && cols.size() == p.over.size()) return true;
  Matrix a(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
  Vector b(static_cast<Eigen::Index>(rows.size()));
  std::vector<std::size_t> over;
  for (std::size_t j : cols)
    over.push_back(p.over[j]);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto ri = static_cast<Eigen::Index>(r);
    b(ri) = p.b(static_cast<Eigen::Index>(rows[r]));
    for (std::size_t k = 0; k < cols.size(); ++k)
      a(ri, static_cast<Eigen::Index>(k)) =
          p.a(static_cast<Eigen::Index>(rows[r]), static_cast<Eigen::Index>(cols[k]));
  }
  p.a = std::move(a);
  p.b = std::move(b);
  p.over = std::move(over);
  return true;
}

}  // namespace intervote::linear

namespace intervote::linear::detail {

Program program(const Polytope& p) {
  Program lp(p.over.size());
  for (std::size_t j = 0; j < p.over.size(); ++j)
    lp.bound(j, p.box[p.over[j]].lo, p.box[p.over[j]].hi);
  for (std::size_t i = 0; i < p.facets(); ++i)
    lp.row(facet(p, i), p.b(static_cast<Eigen::Index>(i)));
  return lp;
}

std::vector<double> restrict_to(const Polytope& p, const Point& x) {
  std::vector<double> out(p.over.size());
  for (std::size_t j = 0; j < p.over.size(); ++j)
    out[j] = x[p.over[j]];
  return out;
}

}  // namespace intervote::linear::detail
