#include "intervote/restriction/box_restriction.hpp"

#include <cmath>
#include <limits>

#include "intervote/error.hpp"

namespace intervote {

BoxRestriction::BoxRestriction(std::shared_ptr<const Domain> domain, Box box, Mode mode)
    : domain_(std::move(domain)), box_(std::move(box)), mode_(mode) {
  check_box(*domain_, box_, /*within_domain=*/false, "restriction");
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
  return mode_ == Mode::keep ? region->keep(box_) : region->forbid(box_);
}

Verdict BoxRestriction::classify(const Box& b) const {
  const Domain& d = *domain_;
  if (mode_ == Mode::keep) {
    if (inside(d, b, box_)) return Verdict::inside;
    return cuts(d, b, box_) ? Verdict::boundary : Verdict::outside;
  }
  // F is the complement of R: b lies in cl(F) when R does not cut it, misses F inside R.
  if (!cuts(d, b, box_)) return Verdict::inside;
  return inside(d, b, box_) ? Verdict::outside : Verdict::boundary;
}

double BoxRestriction::clearance(const Domain& d, const Point& x) const {
  if (!admits(x)) return 0.0;
  if (mode_ == Mode::forbid) return normalized_distance(d, x, nearest(d, box_, x));  // to R
  // Keep K: the distance from x to K's complement, through the nearest face of K.
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i].circular && box_[i] == whole(d[i])) continue;
    const double t = std::min(distance(d[i], x[i], box_[i].lo), distance(d[i], x[i], box_[i].hi));
    m = std::min(m, t / d[i].width());
  }
  return m;
}

double BoxRestriction::violation(const Domain& d, const Point& x) const {
  if (admits(x)) return 0.0;
  if (mode_ == Mode::keep) return normalized_distance(d, x, nearest(d, box_, x));  // to K
  // Inside R: out through its nearest face, not through one on or past the domain's edge.
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    if (c.circular && box_[i] == whole(c)) continue;
    if (c.circular || box_[i].lo > c.min)
      m = std::min(m, distance(c, x[i], box_[i].lo) / c.width());
    if (c.circular || box_[i].hi < c.max)
      m = std::min(m, distance(c, x[i], box_[i].hi) / c.width());
  }
  return m;
}

bool BoxRestriction::admits(const Point& x) const {
  if (mode_ == Mode::keep) return contains(*domain_, box_, x);
  // x ∈ cl(F) = the complement of R's interior, interior relative to the domain: a bound of R
  // on or past the domain's edge is no boundary (as for the regions, which never reach past it).
  for (std::size_t i = 0; i < domain_->size(); ++i) {
    const Component& c = (*domain_)[i];
    const Interval& r = box_[i];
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
