#include "intervote/linear/polytope_region.hpp"

#include <algorithm>
#include <cmath>

#include "intervote/random.hpp"
#include "intervote/region/box_region.hpp"
#include "intervote/region/connected.hpp"
#include "intervote/restriction/restriction.hpp"

#include "polygon2.hpp"
#include "polytope_support.hpp"

namespace intervote::linear {

using namespace detail;

PolytopeRegion::PolytopeRegion(std::shared_ptr<const Domain> domain, std::vector<Polytope> parts)
    : Region(std::move(domain)), parts_(std::move(parts)) {}

PolytopeRegion::PolytopeRegion(std::shared_ptr<const Domain> domain, std::vector<Polytope> parts,
                               std::vector<Box> part_hulls)
    : Region(std::move(domain)), parts_(std::move(parts)) {
  if (part_hulls.size() == parts_.size()) {
    std::call_once(hull_once_, [&] {
      part_hulls_ = std::move(part_hulls);
      hull_ = intervote::hull(this->domain(), std::span<const Box>(part_hulls_));
    });
  }
}

RegionPtr PolytopeRegion::make(std::shared_ptr<const Domain> domain, std::vector<Polytope> parts,
                               std::vector<Box> part_hulls) {
  const bool boxes =
      std::all_of(parts.begin(), parts.end(), [](const Polytope& p) { return p.is_box(); });
  if (!boxes)
    return std::make_shared<PolytopeRegion>(std::move(domain), std::move(parts),
                                            std::move(part_hulls));
  BoxList out;
  for (const Polytope& p : parts)
    out.push_back(linear::hull(*domain, p));  // the box itself, in the core's stored form
  return std::make_shared<BoxRegion>(std::move(domain), std::move(out));
}

void PolytopeRegion::compute_hulls() const {
  std::call_once(hull_once_, [&] {
    part_hulls_.reserve(parts_.size());
    for (const Polytope& p : parts_)
      part_hulls_.push_back(linear::hull(domain(), p));
    hull_ = intervote::hull(domain(), std::span<const Box>(part_hulls_));
  });
}

const std::vector<Box>& PolytopeRegion::part_hulls() const {
  compute_hulls();
  return part_hulls_;
}

std::vector<Polytope> PolytopeRegion::parts_of(std::span<const Box> boxes) {
  std::vector<Polytope> out;
  out.reserve(boxes.size());
  for (const Box& b : boxes)
    out.push_back(from_box(b));
  return out;
}

RegionPtr PolytopeRegion::keep_set(const std::shared_ptr<const Domain>& domain,
                                   std::span<const Polytope> parts, const Polytope& f) {
  PolytopeList out;
  for (const Polytope& p : parts)
    intersect(*domain, p, f, out);
  return make(domain, std::vector<Polytope>(out.begin(), out.end()));
}

RegionPtr PolytopeRegion::forbid_set(const std::shared_ptr<const Domain>& domain,
                                     std::span<const Polytope> parts, const Polytope& r) {
  PolytopeList out;
  for (const Polytope& p : parts)
    subtract(*domain, p, r, out);
  return make(domain, std::vector<Polytope>(out.begin(), out.end()));
}

RegionPtr PolytopeRegion::keep_any(const std::shared_ptr<const Domain>& domain,
                                   std::span<const Polytope> parts,
                                   std::span<const Polytope> sets) {
  // The sets may overlap (a polygon's copies one period apart, on a band narrower than it):
  // what set k adds is its part outside sets 1..k-1, so the parts stay interior-disjoint.
  std::vector<Polytope> all;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    PolytopeList cur;
    for (const Polytope& p : parts)
      intersect(*domain, p, sets[k], cur);
    for (std::size_t j = 0; j < k && !cur.empty(); ++j) {
      PolytopeList next;
      for (const Polytope& p : cur)
        subtract(*domain, p, sets[j], next);
      cur = std::move(next);
    }
    all.insert(all.end(), cur.begin(), cur.end());
  }
  return make(domain, std::move(all));
}

RegionPtr PolytopeRegion::forbid_all(const std::shared_ptr<const Domain>& domain,
                                     std::span<const Polytope> parts,
                                     std::span<const Polytope> sets) {
  // cl(cl(A \ R_1) \ R_2) = cl(A \ (R_1 ∪ R_2)) for closed R_1, R_2. A part whose box the
  // set's box does not cut is kept as it is, without a copy (a polygon's many convex parts
  // each meet few of the region's parts).
  std::vector<Polytope> cur(parts.begin(), parts.end()), next;
  PolytopeList out;
  for (const Polytope& r : sets) {
    next.clear();
    for (Polytope& p : cur) {
      if (!cuts(*domain, p.box, r.box)) {
        next.push_back(std::move(p));
        continue;
      }
      out.clear();
      subtract(*domain, p, r, out);
      for (Polytope& o : out)
        next.push_back(std::move(o));
    }
    std::swap(cur, next);
  }
  return make(domain, std::move(cur));
}

Box PolytopeRegion::hull() const {
  compute_hulls();
  return hull_;
}

bool PolytopeRegion::contains(const Point& x) const {
  return std::any_of(parts_.begin(), parts_.end(),
                     [&](const Polytope& p) { return linear::contains(domain(), p, x); });
}

double PolytopeRegion::measure() const {
  double m = 0;
  for (const Polytope& p : parts_)
    m += volume(domain(), p);
  return m;
}

RegionList PolytopeRegion::pieces() const {
  if (parts_.size() == 1) return cells();
  const std::vector<Box>& hulls = part_hulls();
  // Closed parts that share a point are one piece: pairs whose hulls meet (a sweep), then the
  // exact test.
  const auto groups = connected_groups(
      domain(), std::span<const Box>(hulls),
      [&](std::size_t i, std::size_t j) { return touch(domain(), parts_[i], parts_[j]); });
  if (groups.size() == 1)
    if (RegionPtr self = shared_self()) return {self};
  RegionList out;
  for (const auto& g : groups) {
    std::vector<Polytope> ps;
    std::vector<Box> hs;
    for (std::size_t i : g) {
      ps.push_back(parts_[i]);
      hs.push_back(hulls[i]);
    }
    out.push_back(make(domain_ptr(), std::move(ps), std::move(hs)));
  }
  std::stable_sort(out.begin(), out.end(), [](const RegionPtr& a, const RegionPtr& b) {
    return canonical_less(a->hull(), b->hull());
  });
  return out;
}

RegionList PolytopeRegion::cells() const {
  if (parts_.size() == 1)
    if (RegionPtr self = shared_self()) return {self};
  RegionList out;
  const std::vector<Box>& hulls = part_hulls();
  for (std::size_t i = 0; i < parts_.size(); ++i)
    out.push_back(make(domain_ptr(), {parts_[i]}, {hulls[i]}));
  return out;
}

namespace {

// Where box b lies relative to one part: exact against each facet alone (inside every facet,
// or beyond one), else boundary.
Verdict classify_part(const Domain& d, const Polytope& p, const Box& b) {
  if (!intersects(d, p.box, b)) return Verdict::outside;
  PolytopeList bands;
  band_parts(d, from_box(b), p.over, bands);
  bool all_inside = true, all_outside = true;
  std::vector<double> lo, hi;
  for (const Polytope& bb : bands) {
    bool in = inside(d, bb.box, p.box), out = false;
    for (std::size_t i = 0; i < p.facets(); ++i) {
      const auto row = facet(p, i);
      lo.resize(row.size());
      hi.resize(row.size());
      for (std::size_t j = 0; j < row.size(); ++j) {
        const Interval& v = bb.box[p.over[j]];
        lo[j] = row[j] > 0 ? v.lo : v.hi;
        hi[j] = row[j] > 0 ? v.hi : v.lo;
      }
      const double bound = p.b(static_cast<Eigen::Index>(i));
      if (affine_sign(row, lo, bound) > 0) out = true;
      if (affine_sign(row, hi, bound) > 0) in = false;
    }
    all_inside = all_inside && in;
    all_outside = all_outside && out;
  }
  if (all_inside) return Verdict::inside;
  return all_outside ? Verdict::outside : Verdict::boundary;
}

}  // namespace

Verdict PolytopeRegion::classify(const Box& b) const {
  bool meets = false;
  for (const Polytope& p : parts_) {
    const Verdict v = classify_part(domain(), p, b);
    if (v == Verdict::inside) return v;
    meets = meets || v == Verdict::boundary;
  }
  return meets ? Verdict::boundary : Verdict::outside;
}

RegionPtr PolytopeRegion::keep(const Box& k) const {
  return keep_set(domain_ptr(), parts_, from_box(k));
}

RegionPtr PolytopeRegion::forbid(const Box& r) const {
  return forbid_set(domain_ptr(), parts_, from_box(r));
}

namespace {

// A double point inside p near its centre, nullopt when that point rounds out of p (a part
// thinner than rounding). Over one or two coupled components (unless `chebyshev`) the mean of
// its polygon's vertices; otherwise its Chebyshev centre in normalized coordinates (the centre of
// the largest ball inside it: an exact linear program with the facets' norms as doubles).
std::optional<Point> centre_of(const Domain& d, const Polytope& p, bool chebyshev = false) {
  const std::size_t m = p.over.size();
  Point y = midpoint(d, p.box);
  if (m == 0) return y;
  if (m <= 2 && !chebyshev) {
    boost::container::small_vector<std::pair<double, double>, 8> v;
    Polygon2(p).approximate(v);
    if (v.empty()) return std::nullopt;
    double sx = 0, sy = 0;
    for (const auto& [vx, vy] : v) {
      sx += vx;
      sy += vy;
    }
    y[p.over[0]] = wrap(d[p.over[0]], sx / static_cast<double>(v.size()));
    if (m == 2) y[p.over[1]] = wrap(d[p.over[1]], sy / static_cast<double>(v.size()));
  } else {
    Program lp(m + 1);  // x, then the radius r
    std::vector<double> row(m + 1, 0.0);
    for (std::size_t j = 0; j < m; ++j) {
      const Interval& v = p.box[p.over[j]];
      const double w = d[p.over[j]].width();
      lp.bound(j, v.lo, v.hi);
      std::fill(row.begin(), row.end(), 0.0);
      row[j] = 1;
      row[m] = w;
      lp.row(row, v.hi);  // x_j + w r <= hi
      row[j] = -1;
      lp.row(row, -v.lo);  // lo <= x_j - w r
    }
    lp.bound(m, 0, 1);
    for (std::size_t i = 0; i < p.facets(); ++i) {
      const auto a = facet(p, i);
      double norm = 0;
      for (std::size_t j = 0; j < m; ++j) {
        row[j] = a[j];
        norm = std::hypot(norm, a[j] * d[p.over[j]].width());
      }
      // A normal too large for doubles (coefficients near the overflow): no centre, the
      // caller does without it.
      if (!std::isfinite(norm)) return std::nullopt;
      row[m] = norm;
      lp.row(row, p.b(static_cast<Eigen::Index>(i)));
    }
    std::vector<double> c(m + 1, 0.0);
    c[m] = 1;
    const auto x = lp.solution(c, true);
    if (!x) return std::nullopt;
    for (std::size_t j = 0; j < m; ++j)
      y[p.over[j]] = wrap(d[p.over[j]], (*x)[j].get_d());
  }
  if (!linear::contains(d, p, y)) return std::nullopt;
  return y;
}

// The projection of `target` (values on p's coupled components, band readings) onto the
// polygon of a part over one or two of them, in normalized coordinates, in double precision.
std::vector<double> project_planar(const Domain& d, const Polytope& p,
                                   const std::vector<double>& target) {
  const std::size_t m = p.over.size();
  const double sx = 1 / d[p.over[0]].width(), sy = m == 2 ? 1 / d[p.over[1]].width() : 1.0;
  const double tx = target[0], ty = m == 2 ? target[1] : 0.0;
  boost::container::small_vector<std::pair<double, double>, 8> v;
  Polygon2(p).approximate(v);
  // Inside (the polygon is convex, counter-clockwise, of positive area): the target itself.
  double twice_area = 0;
  for (std::size_t k = 1; k + 1 < v.size(); ++k)
    twice_area += (v[k].first - v[0].first) * (v[k + 1].second - v[0].second) -
                  (v[k + 1].first - v[0].first) * (v[k].second - v[0].second);
  bool inside = v.size() >= 3 && twice_area > 0;
  for (std::size_t k = 0; k < v.size() && inside; ++k) {
    const auto& a = v[k];
    const auto& b = v[(k + 1) % v.size()];
    inside = (b.first - a.first) * (ty - a.second) - (b.second - a.second) * (tx - a.first) >= 0;
  }
  if (inside) return target;
  double best = INFINITY, bx = v.empty() ? tx : v[0].first, by = v.empty() ? ty : v[0].second;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const auto& a = v[k];
    const auto& b = v[(k + 1) % v.size()];
    const double ex = (b.first - a.first) * sx, ey = (b.second - a.second) * sy;
    const double wx = (tx - a.first) * sx, wy = (ty - a.second) * sy;
    const double len = ex * ex + ey * ey;
    const double u = len > 0 ? std::clamp((wx * ex + wy * ey) / len, 0.0, 1.0) : 0.0;
    const double px = a.first + u * (b.first - a.first), py = a.second + u * (b.second - a.second);
    const double dx = (px - tx) * sx, dy = (py - ty) * sy, dist = dx * dx + dy * dy;
    if (dist < best) {
      best = dist;
      bx = px;
      by = py;
    }
  }
  std::vector<double> out{bx};
  if (m == 2) out.push_back(by);
  return out;
}

// The projection of `target` onto a part over three or more coupled components, in normalized
// coordinates, in double precision: Dykstra's alternating projections onto the box and each
// facet (each facet's normal scaled to its largest coefficient), a bounded number of sweeps.
std::vector<double> project_dykstra(const Domain& d, const Polytope& p,
                                    const std::vector<double>& target) {
  const std::size_t m = p.over.size(), n = p.facets();
  std::vector<double> w(m), x(m);
  for (std::size_t j = 0; j < m; ++j) {
    w[j] = d[p.over[j]].width();
    x[j] = target[j] / w[j];
  }
  // Facets in normalized coordinates: (a_j w_j) y <= b, scaled by the largest |a_j w_j|.
  std::vector<std::vector<double>> normal(n, std::vector<double>(m));
  std::vector<double> bound(n), norm2(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = facet(p, i);
    double big = 0;
    for (std::size_t j = 0; j < m; ++j)
      big = std::max(big, std::fabs(a[j]) * w[j]);
    norm2[i] = 0;
    for (std::size_t j = 0; j < m; ++j) {
      normal[i][j] = a[j] / big * w[j];
      norm2[i] += normal[i][j] * normal[i][j];
    }
    bound[i] = p.b(static_cast<Eigen::Index>(i)) / big;
  }
  std::vector<std::vector<double>> inc(n + 1, std::vector<double>(m, 0.0));
  std::vector<double> y(m);
  for (int sweep = 0; sweep < 200; ++sweep) {
    double moved = 0;
    for (std::size_t s = 0; s <= n; ++s) {
      for (std::size_t j = 0; j < m; ++j)
        y[j] = x[j] + inc[s][j];
      std::vector<double> z = y;
      if (s == n) {
        for (std::size_t j = 0; j < m; ++j) {
          const Interval& v = p.box[p.over[j]];
          z[j] = std::clamp(y[j], v.lo / w[j], v.hi / w[j]);
        }
      } else if (std::isfinite(bound[s]) && norm2[s] > 0) {
        double excess = -bound[s];
        for (std::size_t j = 0; j < m; ++j)
          excess += normal[s][j] * y[j];
        if (excess > 0)
          for (std::size_t j = 0; j < m; ++j)
            z[j] = y[j] - excess / norm2[s] * normal[s][j];
      }
      for (std::size_t j = 0; j < m; ++j) {
        inc[s][j] = y[j] - z[j];
        moved = std::max(moved, std::fabs(z[j] - x[j]));
        x[j] = z[j];
      }
    }
    if (moved < 1e-15) break;
  }
  for (std::size_t j = 0; j < m; ++j)
    x[j] *= w[j];
  return x;
}

// The point of p nearest to x among doubles: the projection (in double precision onto the exact
// polygon over one or two coupled components, by alternating projections over more), rounded,
// or one of its neighbours an ulp away on the coupled components, or else the held point
// nearest to it on the segment to p's centre (bisection).
std::optional<Point> nearest_in(const Domain& d, const Polytope& p, const Point& x) {
  if (p.is_box()) return intervote::nearest(d, p.box, x);
  const Point base = intervote::nearest(d, p.box, x);  // the free components
  const std::size_t m = p.over.size();
  // On a circle the nearest reading of x: itself or one period away.
  std::vector<std::size_t> circ;
  for (std::size_t j = 0; j < m; ++j)
    if (d[p.over[j]].circular) circ.push_back(j);
  std::size_t readings = 1, steps = 1;
  for (std::size_t k = 0; k < circ.size(); ++k)
    readings *= 3;
  for (std::size_t j = 0; j < m; ++j)
    steps *= 3;
  std::optional<Point> best, centre;
  double best_distance = 0;
  auto consider = [&](const Point& y) {
    const double dist = normalized_distance(d, x, y);
    if (!best || dist < best_distance) {
      best = y;
      best_distance = dist;
    }
  };
  for (std::size_t code = 0; code < readings; ++code) {
    std::vector<double> target = restrict_to(p, x);
    std::size_t c = code;
    for (std::size_t k : circ) {
      target[k] += static_cast<double>(static_cast<int>(c % 3) - 1) * d[p.over[k]].width();
      c /= 3;
    }
    Point rounded = base;
    if (m > 2) {
      const std::vector<double> y = project_dykstra(d, p, target);
      for (std::size_t j = 0; j < m; ++j)
        rounded[p.over[j]] = y[j];
    } else {
      const std::vector<double> y = project_planar(d, p, target);
      for (std::size_t j = 0; j < m; ++j)
        rounded[p.over[j]] = y[j];
    }
    bool found = false;
    for (std::size_t t = 0; t < steps; ++t) {
      Point y = rounded;
      std::size_t u = t;
      for (std::size_t j = 0; j < m; ++j, u /= 3) {
        double& v = y[p.over[j]];
        if (u % 3 == 1) v = std::nextafter(v, -INFINITY);
        if (u % 3 == 2) v = std::nextafter(v, INFINITY);
        v = wrap(d[p.over[j]], v);
      }
      if (!linear::contains(d, p, y)) continue;
      consider(y);
      found = true;
      if (t == 0) break;  // the rounded point itself: its neighbours are no nearer
    }
    if (found) continue;
    if (!centre) centre = centre_of(d, p);
    if (!centre) continue;
    // Bisect the segment from the rounded projection (out) to the centre (in), along the
    // band coordinates the projection was computed in.
    double out = 0, in = 1;
    auto at = [&](double t) {
      Point y = rounded;
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t i = p.over[j];
        double a = rounded[i], b = (*centre)[i];
        if (d[i].circular && std::fabs(b - a) > d[i].width() / 2)
          b += a > b ? d[i].width() : -d[i].width();
        y[i] = wrap(d[i], a + (b - a) * t);
      }
      return y;
    };
    for (int k = 0; k < 60; ++k) {
      const double mid = (out + in) / 2;
      (linear::contains(d, p, at(mid)) ? in : out) = mid;
    }
    // at(1) may round off the centre (a + (b - a) is not b): then the centre itself.
    const Point y = at(in);
    consider(linear::contains(d, p, y) ? y : *centre);
  }
  return best;
}

}  // namespace

std::optional<Point> PolytopeRegion::nearest(const Point& x) const {
  std::optional<Point> best;
  double best_distance = 0;
  for (const Polytope& p : parts_) {
    auto y = nearest_in(domain(), p, x);
    if (!y) continue;
    const double dist = normalized_distance(domain(), x, *y);
    if (!best || dist < best_distance) {
      best = std::move(y);
      best_distance = dist;
    }
  }
  return best;
}

std::optional<Point> PolytopeRegion::centre() const {
  if (parts_.size() != 1) return std::nullopt;
  return centre_of(domain(), parts_[0], /*chebyshev=*/true);
}

std::optional<Point> PolytopeRegion::sample(Rng& rng) const {
  if (parts_.empty()) return std::nullopt;
  // A part by its volume (the parts overlap only on boundaries); without volume, the first.
  std::vector<double> weight(parts_.size());
  double total = 0;
  for (std::size_t i = 0; i < parts_.size(); ++i)
    total += weight[i] = volume(domain(), parts_[i]);
  std::size_t pick = 0;
  if (total > 0) {
    double u = rng.uniform() * total;
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      if (weight[i] == 0) continue;
      pick = i;
      if (u < weight[i]) break;
      u -= weight[i];
    }
  }
  const Polytope& p = parts_[pick];
  const Box h = part_hulls()[pick];
  const BoxRegion box(domain_ptr(), h);
  for (int attempt = 0; attempt < 256; ++attempt) {
    auto x = box.sample(rng);
    if (x && linear::contains(domain(), p, *x)) return x;
  }
  return nearest_in(domain(), p, midpoint(domain(), h));
}

}  // namespace intervote::linear
