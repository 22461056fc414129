#include "search_space.hpp"

#include <algorithm>
#include <cmath>

#include <nlopt.h>

#include "intervote/restriction/box_restriction.hpp"
#include "intervote/restriction/inequality.hpp"

namespace intervote::nlopt::detail {

namespace {

// Large enough to dominate any violation, finite so that NLopt's arithmetic stays finite.
constexpr double kUndefined = 1e30;

// Signed normalised distance of x_i to the interval v: negative inside, positive outside.
double signed_distance(const Component& c, const Interval& v, double x) {
  if (!c.circular) {
    const double w = c.width();
    return std::max(v.lo - x, x - v.hi) / w;
  }
  const double p = c.width();
  const double to_ends = std::min(distance(c, x, v.lo), distance(c, x, v.hi)) / p;
  return contains(c, v, x) ? -to_ends : to_ends;
}

double box_violation(const Domain& d, const BoxForm& r, const Point& x) {
  double worst = -1.0;  // a box that restricts nothing
  bool any = false;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Interval& v = r.box[i];
    if (v == whole(d[i])) continue;
    const double s = signed_distance(d[i], v, x[i]);
    worst = any ? std::max(worst, s) : s;
    any = true;
  }
  if (r.mode == RestrictionMode::keep) return worst;
  // Forbidding R: inside R the violation is the depth in R, outside it the margin.
  return -worst;
}

}  // namespace

SearchSpace::SearchSpace(const Domain& d, const Box& b) : d_(d), b_(b) {
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double w = width(d[i], b[i]);
    if (w > 0) {
      free_.push_back(i);
      width_.push_back(w);
    }
  }
}

void SearchSpace::point(std::span<const double> u, Point& x) const {
  x.resize(b_.size());
  for (std::size_t i = 0; i < b_.size(); ++i)
    x[i] = b_[i].lo;
  for (std::size_t k = 0; k < free_.size(); ++k) {
    const std::size_t i = free_[k];
    const double t = std::clamp(u[k], 0.0, 1.0);
    const Component& c = d_[i];
    if (!c.circular) {
      // Exact at both ends, so a search may reach a face of the box.
      x[i] = t >= 1.0 ? b_[i].hi : std::min(b_[i].lo + t * width_[k], b_[i].hi);
    } else {
      x[i] = t >= 1.0 ? wrap(c, b_[i].hi) : wrap(c, b_[i].lo + t * width_[k]);
    }
  }
}

double SearchSpace::offset(std::size_t i, double xi) const {
  const Component& c = d_[i];
  if (!c.circular) return xi - b_[i].lo;
  double o = wrap(c, xi) - b_[i].lo;
  if (o < 0) o += c.width();
  return o;
}

double violation(const Domain& d, const Restriction& r, const Point& x) {
  if (const Inequality* p = r.as_inequality()) {
    const double g = p->g(std::span<const double>(x.data(), x.size()));
    return std::isnan(g) ? kUndefined : std::clamp(g, -kUndefined, kUndefined);
  }
  if (const BoxForm* b = r.as_box()) return box_violation(d, *b, x);
  return r.admits(x) ? 0.0 : 1.0;
}

Violation violation(const Domain& d, std::span<const RestrictionPtr> rs, const Point& x) {
  Violation v;
  bool any = false;
  for (const RestrictionPtr& r : rs) {
    const double s = violation(d, *r, x);
    v.worst = any ? std::max(v.worst, s) : s;
    any = true;
  }
  if (v.worst > 0) return v;
  v.admitted =
      std::all_of(rs.begin(), rs.end(), [&](const RestrictionPtr& r) { return r->admits(x); });
  return v;
}

Verdict judge(std::span<const RestrictionPtr> rs, const Box& b) {
  bool all_inside = true;
  for (const RestrictionPtr& r : rs) {
    const Verdict v = r->classify(b);
    if (v == Verdict::outside) return Verdict::outside;
    all_inside = all_inside && v == Verdict::inside;
  }
  return all_inside ? Verdict::inside : Verdict::boundary;
}

std::pair<Box, Box> split(const Domain& d, const Box& b, std::size_t i) {
  const Component& c = d[i];
  const Interval& v = b[i];
  Box lo = b, hi = b;
  double m = 0;
  if (!c.circular) {
    m = v.lo + (v.hi - v.lo) / 2;
  } else {
    m = wrap(c, v.lo + width(c, v) / 2);
  }
  lo[i].hi = (c.circular && m == c.min) ? c.max : m;
  hi[i].lo = (c.circular && m == c.max) ? c.min : m;
  return {lo, hi};
}

int nlopt_algorithm(LocalAlgorithm a, std::size_t dimension) {
  switch (a) {
    case LocalAlgorithm::cobyla:
      return NLOPT_LN_COBYLA;
    case LocalAlgorithm::bobyqa:
      return dimension >= 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA;
    case LocalAlgorithm::nelder_mead:
      return dimension >= 2 ? NLOPT_LN_NELDERMEAD : NLOPT_LN_SBPLX;
    case LocalAlgorithm::subplex:
      return NLOPT_LN_SBPLX;
  }
  return NLOPT_LN_SBPLX;
}

}  // namespace intervote::nlopt::detail
