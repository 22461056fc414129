#include "intervote/linear/polytope.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "polygon2.hpp"
#include "polytope_support.hpp"

namespace intervote::linear {

using namespace detail;

namespace {

// Whether simplify left facets that only a linear program can decide (two or more: one facet
// that does not exclude the box leaves some of it).
bool feasible_after_simplify(const Polytope& p) {
  if (p.facets() <= 1) return true;
  if (p.over.size() <= 2) return !Polygon2(p).empty();
  return program(p).feasible();
}

std::vector<double> unit(std::size_t n, std::size_t j) {
  std::vector<double> c(n, 0.0);
  c[j] = 1.0;
  return c;
}

// A point at the seam, written as max rather than min (an interval of a component in the band
// ends at max, never starts there): the interval the core's boxes store for it.
Interval stored(const Component& c, Interval v) {
  if (c.circular && v.lo == c.max) return {c.min, c.min};
  return v;
}

// Parts of r (a result of the interval algebra on a, an interval in the band) in a's band: an
// arc through the seam is cut at it, and the seam's point is read as the end a holds.
void into_band(const Component& c, const Interval& a, const Interval& r, IntervalList& out) {
  if (!c.circular || (a.lo <= r.lo && r.hi <= a.hi && r.lo <= r.hi)) {
    out.push_back(r);
    return;
  }
  if (r.lo > r.hi) {
    into_band(c, a, {r.lo, c.max}, out);
    into_band(c, a, {c.min, r.hi}, out);
    return;
  }
  if (r.lo == c.min && r.hi == c.min && a.hi == c.max) out.push_back({c.max, c.max});
}

bool has(const std::vector<std::size_t>& over, std::size_t c) {
  return std::binary_search(over.begin(), over.end(), c);
}

// Whether some point of p has x_c strictly beyond `value` (above when `above`).
bool beyond(const Polytope& p, std::size_t c, double value, bool above) {
  const auto j =
      static_cast<std::size_t>(std::lower_bound(p.over.begin(), p.over.end(), c) - p.over.begin());
  if (j == p.over.size() || p.over[j] != c) {
    const Interval& v = p.box[c];
    return above ? v.hi > value : v.lo < value;
  }
  if (p.over.size() <= 2) {
    // Strictly beyond `value` somewhere: some vertex lies beyond the line x_c = value.
    double a[2] = {0, 0};
    a[j] = above ? 1 : -1;
    return Polygon2(p).beyond({a[0], a[1], above ? value : -value});
  }
  const auto opt = program(p).optimum(unit(p.over.size(), j), above);
  if (!opt) return false;
  return above ? cmp(*opt, mpq_class(value)) > 0 : cmp(*opt, mpq_class(value)) < 0;
}

// p over `over` (a superset of its own components).
void widen_to(Polytope& p, const std::vector<std::size_t>& over) {
  p.a = widen(p, over);
  p.over = over;
}

// The part of cl(p \ q) that the facets of q cut from p ⊆ q's box: outside facet i and inside
// facets 1..i-1, each kept when some point of it lies strictly outside facet i.
void peel_facets(const Domain& d, const Polytope& p, const Polytope& q, PolytopeList& out) {
  const std::vector<std::size_t> over = merge(p.over, q.over);
  Polytope inside = p;
  widen_to(inside, over);
  const Matrix qa = widen(q, over);
  std::vector<double> c(over.size());
  for (std::size_t i = 0; i < q.facets(); ++i) {
    for (std::size_t j = 0; j < over.size(); ++j)
      c[j] = qa(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    const double b = q.b(static_cast<Eigen::Index>(i));
    // Whether some point of `inside` lies strictly outside facet i (else nothing is cut).
    bool cut = false;
    if (over.size() <= 2) {
      const Polygon2 poly(inside);
      if (poly.empty()) return;  // nothing of p is left inside q's facets so far
      cut = poly.beyond({c[0], over.size() == 2 ? c[1] : 0.0, b});
    } else {
      const auto opt = program(inside).optimum(c, true);
      if (!opt) return;
      cut = cmp(*opt, mpq_class(b)) > 0;
    }
    if (!cut) continue;  // p lies inside facet i: nothing outside it
    Polytope piece = inside;
    std::vector<double> minus(c.size());
    for (std::size_t j = 0; j < c.size(); ++j)
      minus[j] = -c[j];
    add_facet(piece, minus, -b);
    if (simplify(d, piece)) out.push_back(std::move(piece));
    add_facet(inside, c, b);
    if (!simplify(d, inside) || !feasible_after_simplify(inside)) return;
    widen_to(inside, over);
  }
}

void peel_box(const Domain& d, const Polytope& s, const Polytope& q, std::size_t i,
              PolytopeList& out) {
  if (i == d.size()) {
    peel_facets(d, s, q, out);
    return;
  }
  IntervalList outside, inside;
  difference(d[i], s.box[i], q.box[i], outside, inside);
  if (inside.empty()) {
    out.push_back(s);
    return;
  }
  const bool coupled = has(s.over, i);
  IntervalList parts;
  for (const Interval& o : outside) {
    parts.clear();
    if (coupled)
      into_band(d[i], s.box[i], o, parts);
    else
      parts.push_back(o);
    for (const Interval& ob : parts) {
      Polytope piece = s;
      piece.box[i] = ob;
      if (coupled) {
        // The closure of the part outside q: some point must lie strictly away from q's
        // interval at each end the interval touches.
        const bool lo_open = contains(d[i], q.box[i], ob.lo);
        const bool hi_open = contains(d[i], q.box[i], ob.hi);
        if ((lo_open || hi_open) && ob.degenerate()) continue;
        if (!simplify(d, piece)) continue;
        bool ok = true;
        if (hi_open) ok = beyond(piece, i, ob.hi, false);
        if (ok && lo_open) ok = beyond(piece, i, ob.lo, true);
        if (ok && !lo_open && !hi_open) ok = feasible_after_simplify(piece);
        if (!ok) continue;
      }
      out.push_back(std::move(piece));
    }
  }
  for (const Interval& in : inside) {
    parts.clear();
    // q's facets read the component in q's band: a slab at the seam's point takes q's reading.
    if (coupled)
      into_band(d[i], s.box[i], in, parts);
    else if (has(q.over, i))
      into_band(d[i], q.box[i], in, parts);
    else
      parts.push_back(in);
    for (const Interval& ib : parts) {
      // A degenerate slab of a non-degenerate interval lies in the closure of the parts
      // outside, when no facet couples the component (as in the core's peeling).
      if (!coupled && ib.degenerate() && !s.box[i].degenerate()) continue;
      Polytope slab = s;
      slab.box[i] = ib;
      if (coupled && (!simplify(d, slab) || !feasible_after_simplify(slab))) continue;
      peel_box(d, slab, q, i + 1, out);
    }
  }
}

// Whether q misses p: their boxes share no point, or (on a component no facet of p couples)
// meet only in a point of a wider interval, or a facet of q lies strictly beyond p's box.
bool misses(const Domain& d, const Polytope& p, const Polytope& q) {
  for (std::size_t c = 0; c < d.size(); ++c) {
    IntervalList meet;
    intersection(d[c], p.box[c], q.box[c], meet);
    if (meet.empty()) return true;
    if (has(p.over, c)) continue;
    bool thick = false;
    for (const Interval& s : meet)
      thick = thick || !s.degenerate() || p.box[c].degenerate();
    if (!thick) return true;
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < q.facets(); ++i) {
    const auto row = facet(q, i);
    v.resize(row.size());
    bool band = true;
    for (std::size_t j = 0; j < row.size(); ++j) {
      const Interval& iv = p.box[q.over[j]];
      const Component& comp = d[q.over[j]];
      // At the seam's point p's reading may not be q's: no shortcut there.
      band = band && iv.lo <= iv.hi && !(comp.circular && (iv.lo == comp.min || iv.hi == comp.max));
      v[j] = row[j] > 0 ? iv.lo : iv.hi;
    }
    if (band && affine_sign(row, v, q.b(static_cast<Eigen::Index>(i))) > 0) return true;
  }
  return false;
}

void intersect_from(const Domain& d, const Polytope& p, const Polytope& q, Polytope& work,
                    std::size_t i, PolytopeList& out) {
  if (i == d.size()) {
    Polytope r = work;
    add_facets(r, p);
    add_facets(r, q);
    if (simplify(d, r) && feasible_after_simplify(r)) out.push_back(std::move(r));
    return;
  }
  IntervalList parts;
  const bool pf = has(p.over, i), qf = has(q.over, i);
  if (pf && qf) {
    // Both in the band: the plain intersection (a meeting only across the seam, where both
    // carry facets on the component, is a lower-dimensional slice this leaves out).
    const Interval a = p.box[i], b = q.box[i];
    if (std::max(a.lo, b.lo) <= std::min(a.hi, b.hi))
      parts.push_back({std::max(a.lo, b.lo), std::min(a.hi, b.hi)});
  } else if (pf || qf) {
    // On the circle, read in the band of the side whose facets use the component.
    IntervalList meet;
    intersection(d[i], p.box[i], q.box[i], meet);
    for (const Interval& m : meet)
      into_band(d[i], (pf ? p : q).box[i], m, parts);
  } else {
    intersection(d[i], p.box[i], q.box[i], parts);
  }
  for (const Interval& s : parts) {
    work.box[i] = s;
    intersect_from(d, p, q, work, i + 1, out);
  }
}

// For a seam combination of touch(): true or false when the faces' bounds decide, nullopt for
// a near tie.
std::optional<bool> seam_touch(const Domain& d, const Polytope& a, const Polytope& b,
                               const std::vector<std::size_t>& over, std::size_t combo,
                               const std::vector<std::size_t>& circ) {
  Polytope fa = a, fb = b;
  fa.a = widen(a, over);
  fa.over = over;
  fb.a = widen(b, over);
  fb.over = over;
  std::size_t code = combo;
  for (std::size_t k = 0; k < circ.size(); ++k, code /= 3) {
    const std::size_t how = code % 3, c = over[circ[k]];
    if (how == 0) continue;
    const double xa = how == 1 ? d[c].max : d[c].min, xb = how == 1 ? d[c].min : d[c].max;
    fa.box[c] = {xa, xa};
    fb.box[c] = {xb, xb};
  }
  const Polygon2 pa(fa), pb(fb);
  if (pa.empty() || pb.empty()) return false;
  // Components read the same on both sides must overlap.
  code = combo;
  std::vector<std::size_t> how(over.size(), 0);
  for (std::size_t k = 0; k < circ.size(); ++k, code /= 3)
    how[circ[k]] = code % 3;
  for (std::size_t j = 0; j < over.size(); ++j) {
    if (how[j] != 0) continue;
    const Interval u = pa.bounds(static_cast<int>(j)), v = pb.bounds(static_cast<int>(j));
    if (u.hi < v.lo || v.hi < u.lo) return false;
    auto two_up = [](double x) { return std::nextafter(std::nextafter(x, INFINITY), INFINITY); };
    const bool clear = two_up(v.lo) <= u.hi && two_up(u.lo) <= v.hi;
    const bool exact_tie = (u.hi == v.lo && u.hi == u.lo) || (v.hi == u.lo && v.hi == v.lo);
    if (!clear && !exact_tie) return std::nullopt;
  }
  return true;
}

}  // namespace

Polytope from_box(const Box& b) {
  Polytope p;
  p.box = b;
  p.a = Matrix(0, 0);
  p.b = Vector(0);
  return p;
}

std::vector<std::pair<PlaneLine, PlaneLine>> polygon_vertices(const Polytope& p, std::size_t x,
                                                              std::size_t y) {
  Polytope q = p;
  widen_to(q, {x, y});
  std::vector<std::pair<Line, Line>> lines;
  Polygon2(q).vertex_lines(lines);
  std::vector<std::pair<PlaneLine, PlaneLine>> out;
  out.reserve(lines.size());
  for (const auto& [i, j] : lines)
    out.push_back({{i.a, i.b, i.c}, {j.a, j.b, j.c}});
  return out;
}

bool empty(const Domain& d, const Polytope& p) {
  Polytope s = p;
  return !simplify(d, s) || !feasible_after_simplify(s);
}

Box hull(const Domain& d, const Polytope& p) {
  Box out = p.box;
  if (p.facets() > 0 && p.over.size() <= 2) {
    const Polygon2 poly(p);
    if (!poly.empty())
      for (int k = 0; k < static_cast<int>(p.over.size()); ++k)
        out[p.over[static_cast<std::size_t>(k)]] = poly.bounds(k);
  } else if (p.facets() > 0) {
    const Program lp = program(p);
    for (std::size_t j = 0; j < p.over.size(); ++j) {
      const auto c = unit(p.over.size(), j);
      const auto lo = lp.optimum(c, false), hi = lp.optimum(c, true);
      if (!lo || !hi) continue;  // empty: callers never ask
      out[p.over[j]] = {bracket(*lo).lo, bracket(*hi).hi};
    }
  }
  for (std::size_t c = 0; c < d.size(); ++c)
    out[c] = stored(d[c], out[c]);
  return out;
}

bool contains(const Domain& d, const Polytope& p, const Point& x) {
  for (std::size_t c = 0; c < d.size(); ++c)
    if (!has(p.over, c) && !intervote::contains(d[c], p.box[c], x[c])) return false;
  return any_reading(d, p, x, [&](const std::vector<double>& v) {
    for (std::size_t j = 0; j < p.over.size(); ++j)
      if (v[j] < p.box[p.over[j]].lo || v[j] > p.box[p.over[j]].hi) return false;
    for (std::size_t i = 0; i < p.facets(); ++i)
      if (affine_sign(facet(p, i), v, p.b(static_cast<Eigen::Index>(i))) > 0) return false;
    return true;
  });
}

bool touch(const Domain& d, const Polytope& p, const Polytope& q) {
  const std::vector<std::size_t> over = merge(p.over, q.over);
  for (std::size_t c = 0; c < d.size(); ++c)
    if (!has(over, c) && !intersects(d[c], p.box[c], q.box[c])) return false;
  if (over.empty()) return true;
  PolytopeList ps, qs;
  band_parts(d, p, over, ps);
  band_parts(d, q, over, qs);
  const std::size_t m = over.size();
  std::vector<std::size_t> circ;
  for (std::size_t j = 0; j < m; ++j)
    if (d[over[j]].circular) circ.push_back(j);
  std::size_t combos = 1;
  for (std::size_t k = 0; k < circ.size(); ++k)
    combos *= 3;
  for (const Polytope& a : ps)
    for (const Polytope& b : qs) {
      const Matrix wa = widen(a, over), wb = widen(b, over);
      for (std::size_t combo = 0; combo < combos; ++combo) {
        if (combo == 0 && m == 2) {
          // The same reading on both: a's polygon clipped by b's box and facets.
          Polytope both = a;
          both.a = wa;
          both.over = over;
          for (std::size_t j = 0; j < m; ++j) {
            const Interval u = a.box[over[j]], v = b.box[over[j]];
            both.box[over[j]] = {std::max(u.lo, v.lo), std::min(u.hi, v.hi)};
          }
          if (both.box[over[0]].lo > both.box[over[0]].hi ||
              both.box[over[1]].lo > both.box[over[1]].hi)
            continue;
          Polygon2 poly(both);
          for (Eigen::Index i = 0; i < wb.rows() && !poly.empty(); ++i)
            poly.clip({wb(i, 0), wb(i, 1), b.b(i)});
          if (!poly.empty()) return true;
          continue;
        }
        // Variables: x (a's point) then y (b's point), the same point of the domain.
        Program lp(2 * m);
        bool possible = true;
        for (std::size_t j = 0; j < m; ++j) {
          lp.bound(j, a.box[over[j]].lo, a.box[over[j]].hi);
          lp.bound(m + j, b.box[over[j]].lo, b.box[over[j]].hi);
        }
        std::vector<double> row(2 * m, 0.0);
        std::size_t code = combo;
        for (std::size_t j = 0, k = 0; j < m; ++j) {
          const Component& c = d[over[j]];
          std::size_t how = 0;
          if (k < circ.size() && circ[k] == j) {
            how = code % 3;
            code /= 3;
            ++k;
          }
          if (how == 0) {
            std::fill(row.begin(), row.end(), 0.0);
            row[j] = 1;
            row[m + j] = -1;
            lp.row(row, 0, true);
            continue;
          }
          // Across the seam: a at max and b at min, or the other way round.
          const double xa = how == 1 ? c.max : c.min, xb = how == 1 ? c.min : c.max;
          const Interval ia = a.box[over[j]], ib = b.box[over[j]];
          if (xa < ia.lo || xa > ia.hi || xb < ib.lo || xb > ib.hi) possible = false;
          lp.bound(j, xa, xa);
          lp.bound(m + j, xb, xb);
        }
        if (!possible) continue;
        if (m <= 2) {
          // Across the seam in the plane: the faces of a and b on it, compared by their
          // tight bounds on the other component; a near tie goes to the linear program.
          if (const auto t = seam_touch(d, a, b, over, combo, circ)) {
            if (*t) return true;
            continue;
          }
        }
        for (Eigen::Index i = 0; i < wa.rows(); ++i) {
          std::fill(row.begin(), row.end(), 0.0);
          for (std::size_t j = 0; j < m; ++j)
            row[j] = wa(i, static_cast<Eigen::Index>(j));
          lp.row(row, a.b(i));
        }
        for (Eigen::Index i = 0; i < wb.rows(); ++i) {
          std::fill(row.begin(), row.end(), 0.0);
          for (std::size_t j = 0; j < m; ++j)
            row[m + j] = wb(i, static_cast<Eigen::Index>(j));
          lp.row(row, b.b(i));
        }
        if (lp.feasible()) return true;
      }
    }
  return false;
}

void intersect(const Domain& d, const Polytope& p, const Polytope& q, PolytopeList& out) {
  const std::vector<std::size_t> over = merge(p.over, q.over);
  PolytopeList ps, qs;
  band_parts(d, p, over, ps);
  band_parts(d, q, over, qs);
  for (const Polytope& a : ps)
    for (const Polytope& b : qs) {
      Polytope work = from_box(a.box);
      intersect_from(d, a, b, work, 0, out);
    }
}

void subtract(const Domain& d, const Polytope& p, const Polytope& q, PolytopeList& out) {
  if (p.is_box() && q.is_box()) {
    BoxList boxes;
    intervote::subtract(d, p.box, q.box, boxes);
    for (Box& b : boxes)
      out.push_back(from_box(std::move(b)));
    return;
  }
  PolytopeList ps;
  band_parts(d, p, merge(p.over, q.over), ps);
  for (const Polytope& s : ps) {
    if (misses(d, s, q)) {
      out.push_back(s);
      continue;
    }
    peel_box(d, s, q, 0, out);
  }
}

}  // namespace intervote::linear

namespace intervote::linear {

namespace {

// Lasserre's recursion: vol(P) = (1/n) sum_i b_i / |a_ij| vol(projection of facet i), for
// P = {x : A x <= b} bounded in n dimensions, each facet projected along the component j where
// its normal is largest (the origin should lie near P: callers translate to its box's centre).
double lasserre(const std::vector<std::vector<double>>& a, const std::vector<double>& b,
                std::size_t n) {
  const std::size_t m = b.size();
  if (n == 1) {
    double lo = -INFINITY, hi = INFINITY;
    for (std::size_t i = 0; i < m; ++i) {
      if (a[i][0] > 0) hi = std::min(hi, b[i] / a[i][0]);
      if (a[i][0] < 0) lo = std::max(lo, b[i] / a[i][0]);
      if (a[i][0] == 0 && b[i] < 0) return 0;
    }
    return hi > lo ? hi - lo : 0;
  }
  double sum = 0;
  for (std::size_t i = 0; i < m; ++i) {
    std::size_t j = 0;
    for (std::size_t k = 1; k < n; ++k)
      if (std::fabs(a[i][k]) > std::fabs(a[i][j])) j = k;
    const double pivot = a[i][j];
    if (pivot == 0) continue;
    // Facet i: x_j = (b_i - sum_{k != j} a_ik x_k) / pivot, substituted into the others.
    std::vector<std::vector<double>> fa;
    std::vector<double> fb;
    bool counted_elsewhere = false, empty_facet = false;
    for (std::size_t r = 0; r < m && !empty_facet; ++r) {
      if (r == i) continue;
      const double f = a[r][j] / pivot;
      std::vector<double> row;
      double scale = 0;
      for (std::size_t k = 0; k < n; ++k) {
        if (k == j) continue;
        row.push_back(a[r][k] - f * a[i][k]);
        scale = std::max(scale, std::fabs(row.back()));
      }
      const double rhs = b[r] - f * b[i];
      const double size = std::fabs(b[r]) + std::fabs(f * b[i]) + 1e-300;
      if (scale <= 1e-12 * (std::fabs(a[r][j]) + 1)) {
        // Parallel to facet i: it excludes the facet, or coincides with it (then the facet
        // is counted once, by the first of the two facing the same way).
        if (rhs < -1e-12 * size) empty_facet = true;
        if (std::fabs(rhs) <= 1e-12 * size && f > 0 && r < i) counted_elsewhere = true;
        continue;
      }
      fa.push_back(std::move(row));
      fb.push_back(rhs);
    }
    if (empty_facet || counted_elsewhere) continue;
    sum += b[i] / std::fabs(pivot) * lasserre(fa, fb, n - 1);
  }
  return std::max(0.0, sum / static_cast<double>(n));
}

}  // namespace

double volume(const Domain& d, const Polytope& p) {
  double v = 1;
  for (std::size_t c = 0; c < d.size(); ++c)
    if (!std::binary_search(p.over.begin(), p.over.end(), c)) v *= width(d[c], p.box[c]);
  const std::size_t n = p.over.size();
  if (n == 0 || v == 0) return v;
  if (n == 2) return v * detail::Polygon2(p).area();
  if (n == 1) {
    const Interval b = detail::Polygon2(p).bounds(0);
    return v * (b.hi - b.lo);
  }
  // The coupled components: box bounds and facets, about the box's centre.
  std::vector<double> centre(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Interval& iv = p.box[p.over[j]];
    if (iv.degenerate()) return 0;
    centre[j] = iv.lo + (iv.hi - iv.lo) / 2;
  }
  std::vector<std::vector<double>> a;
  std::vector<double> b;
  for (std::size_t j = 0; j < n; ++j) {
    const Interval& iv = p.box[p.over[j]];
    std::vector<double> row(n, 0.0);
    row[j] = 1;
    a.push_back(row);
    b.push_back(iv.hi - centre[j]);
    row[j] = -1;
    a.push_back(row);
    b.push_back(centre[j] - iv.lo);
  }
  for (std::size_t i = 0; i < p.facets(); ++i) {
    const auto row = detail::facet(p, i);
    double shift = 0;
    for (std::size_t j = 0; j < n; ++j)
      shift += row[j] * centre[j];
    a.emplace_back(row.begin(), row.end());
    b.push_back(p.b(static_cast<Eigen::Index>(i)) - shift);
  }
  return v * lasserre(a, b, n);
}

}  // namespace intervote::linear
