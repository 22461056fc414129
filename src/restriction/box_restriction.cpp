#include "intervote/restriction/box_restriction.hpp"

#include <cmath>
#include <limits>

#include "intervote/error.hpp"

namespace intervote {

BoxRestriction::BoxRestriction(std::shared_ptr<const Domain> domain, Box box, Mode mode)
    : domain_(std::move(domain)), form_{std::move(box), mode} {
  check_box(*domain_, form_.box, /*within_domain=*/false, "restriction");
}

std::shared_ptr<BoxRestriction> BoxRestriction::from_bounds(
    std::shared_ptr<const Domain> domain,
    const std::vector<std::pair<std::string, Interval>>& bounds, Mode mode,
    const std::string& field) {
  Box box = whole(*domain);
  std::vector<bool> named(domain->size(), false);
  for (const auto& [name, v] : bounds) {
    std::string f = field + '.';
    f += name;
    const std::size_t i = domain->index(name, f);
    if (named[i]) throw InputError(f, "component named twice");
    named[i] = true;
    box[i] = make_interval((*domain)[i], v.lo, v.hi, /*within_domain=*/false, f);
  }
  return std::make_shared<BoxRestriction>(std::move(domain), std::move(box), mode);
}

RegionPtr BoxRestriction::apply(const RegionPtr& region) const {
  return form_.mode == Mode::keep ? region->keep(form_.box) : region->forbid(form_.box);
}

Verdict BoxRestriction::classify(const Box& b) const {
  const Domain& d = *domain_;
  if (form_.mode == Mode::keep) {
    if (inside(d, b, form_.box)) return Verdict::inside;
    return cuts(d, b, form_.box) ? Verdict::boundary : Verdict::outside;
  }
  // F is the complement of R: b lies in cl(F) when R does not cut it, misses F inside R.
  if (!cuts(d, b, form_.box)) return Verdict::inside;
  return inside(d, b, form_.box) ? Verdict::outside : Verdict::boundary;
}

void BoxRestriction::separate(const Box& b, BoxList& outer, BoxList& inner) const {
  const Domain& d = *domain_;
  outer.clear();
  inner.clear();
  // keep K: admitted b ∩ K, the rest cl(b \ K); forbid R: the other way round.
  BoxList& in = form_.mode == Mode::keep ? outer : inner;
  BoxList& out = form_.mode == Mode::keep ? inner : outer;
  intersect(d, b, form_.box, in);
  subtract(d, b, form_.box, out);
}

double BoxRestriction::clearance(const Domain& d, const Point& x) const {
  if (!admits(x)) return 0.0;
  if (form_.mode == Mode::forbid)
    return normalized_distance(d, x, nearest(d, form_.box, x));  // to R
  // Keep K: the distance from x to K's complement, through the nearest face of K.
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i].circular && form_.box[i] == whole(d[i])) continue;
    const double t =
        std::min(distance(d[i], x[i], form_.box[i].lo), distance(d[i], x[i], form_.box[i].hi));
    m = std::min(m, t / d[i].width());
  }
  return m;
}

double BoxRestriction::violation(const Domain& d, const Point& x) const {
  if (admits(x)) return 0.0;
  if (form_.mode == Mode::keep) return normalized_distance(d, x, nearest(d, form_.box, x));  // to K
  // Inside R: out through its nearest face, not through one on or past the domain's edge.
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    if (c.circular && form_.box[i] == whole(c)) continue;
    if (c.circular || form_.box[i].lo > c.min)
      m = std::min(m, distance(c, x[i], form_.box[i].lo) / c.width());
    if (c.circular || form_.box[i].hi < c.max)
      m = std::min(m, distance(c, x[i], form_.box[i].hi) / c.width());
  }
  return m;
}

bool BoxRestriction::admits(const Point& x) const {
  if (form_.mode == Mode::keep) return contains(*domain_, form_.box, x);
  // x ∈ cl(F) = the complement of R's interior, interior relative to the domain: a bound of R
  // on or past the domain's edge is no boundary (as for the regions, which never reach past it).
  for (std::size_t i = 0; i < domain_->size(); ++i) {
    const Component& c = (*domain_)[i];
    const Interval& r = form_.box[i];
    if (r.degenerate()) return true;
    if (!c.circular) {
      const bool above = r.lo < x[i] || (r.lo <= c.min && r.lo <= x[i]);
      const bool below = x[i] < r.hi || (r.hi >= c.max && x[i] <= r.hi);
      if (!(above && below)) return true;
      continue;
    }
    if (r == whole(c)) continue;  // the whole circle: interior everywhere
    // Strictly inside the arc: in it and on neither end.
    const double t = wrap(c, x[i]);
    if (!contains(c, r, t) || t == r.lo || t == wrap(c, r.hi)) return true;
  }
  return false;
}

}  // namespace intervote
