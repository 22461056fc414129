#pragma once

#include <cstddef>
#include <vector>

#include "intervote/linear/polytope.hpp"

#include "exact_lp.hpp"

namespace intervote::linear::detail {

// Row i of p's facets as a contiguous span (the matrix is row-major).
inline std::span<const double> facet(const Polytope& p, std::size_t i) {
  return {p.a.data() + i * static_cast<std::size_t>(p.a.cols()),
          static_cast<std::size_t>(p.a.cols())};
}

// The union of two increasing component lists.
std::vector<std::size_t> merge(const std::vector<std::size_t>& a,
                               const std::vector<std::size_t>& b);
// p's facets rewritten over `over` (a superset of p.over), zero columns where p has none.
Matrix widen(const Polytope& p, const std::vector<std::size_t>& over);
// Appends q's facets to p (p.over becomes the union).
void add_facets(Polytope& p, const Polytope& q);
void add_facet(Polytope& p, std::span<const double> a, double b);

// Cuts p into parts whose intervals on `comps` lie in the band [min, max] (an arc through the
// seam becomes its two sides), appended to `out`.
void band_parts(const Domain& d, const Polytope& p, const std::vector<std::size_t>& comps,
                PolytopeList& out);

using linear::simplify;

// The linear program of p over its `over` components (variables in that order).
Program program(const Polytope& p);

// Values of x on p's `over` components.
std::vector<double> restrict_to(const Polytope& p, const Point& x);

// Whether `test` holds for some reading of x on p's coupled components: on a circular one the
// seam's point is both min and max, so each such value is tried both ways.
template <class Test>
bool any_reading(const Domain& d, const Polytope& p, const Point& x, Test&& test) {
  std::vector<double> v = restrict_to(p, x);
  std::vector<std::size_t> seam;
  for (std::size_t j = 0; j < p.over.size(); ++j) {
    const Component& c = d[p.over[j]];
    if (c.circular && (v[j] == c.min || v[j] == c.max)) seam.push_back(j);
  }
  for (std::size_t mask = 0; mask < (std::size_t{1} << seam.size()); ++mask) {
    for (std::size_t k = 0; k < seam.size(); ++k) {
      const Component& c = d[p.over[seam[k]]];
      v[seam[k]] = (mask >> k) & 1 ? c.max : c.min;
    }
    if (test(v)) return true;
  }
  return false;
}

}  // namespace intervote::linear::detail
