#include "polygon2.hpp"

#include "exact_sign.hpp"

#include <array>
#include <cmath>
#include <limits>

#include <gmpxx.h>

namespace intervote::linear::detail {

namespace {

// The sign of the determinant of rows p, q, r (each a b c).
int det3_sign(const Line& p, const Line& q, const Line& r) {
  const double m1 = q.b * r.c - q.c * r.b, m2 = q.a * r.c - q.c * r.a, m3 = q.a * r.b - q.b * r.a;
  const double det = p.a * m1 - p.b * m2 + p.c * m3;
  const double perm = std::fabs(p.a) * (std::fabs(q.b * r.c) + std::fabs(q.c * r.b)) +
                      std::fabs(p.b) * (std::fabs(q.a * r.c) + std::fabs(q.c * r.a)) +
                      std::fabs(p.c) * (std::fabs(q.a * r.b) + std::fabs(q.b * r.a));
  // First-order rounding error of this evaluation is below 3 eps * perm; 2e-15 is ~9 eps.
  // Below 2^-900 products may have lost bits to underflow: decide exactly.
  if (std::isfinite(perm) && perm > 0x1p-900 && std::fabs(det) > 2e-15 * perm)
    return det > 0 ? 1 : -1;
  if (tame(p.a) && tame(p.b) && tame(p.c) && tame(q.a) && tame(q.b) && tame(q.c) && tame(r.a) &&
      tame(r.b) && tame(r.c)) {
    // The six products of three, each exactly four doubles, summed exactly.
    std::array<double, 24> t;
    std::size_t n = 0;
    auto add = [&](double x, double y, double z, double sign) {
      double h, l, a, b, c, d;
      two_product(x, y, h, l);
      two_product(h, z, a, b);
      two_product(l, z, c, d);
      t[n++] = sign * a;
      t[n++] = sign * b;
      t[n++] = sign * c;
      t[n++] = sign * d;
    };
    add(p.a, q.b, r.c, 1);
    add(p.a, q.c, r.b, -1);
    add(p.b, q.a, r.c, -1);
    add(p.b, q.c, r.a, 1);
    add(p.c, q.a, r.b, 1);
    add(p.c, q.b, r.a, -1);
    return sum_sign(t);
  }
  const mpq_class pa(p.a), pb(p.b), pc(p.c), qa(q.a), qb(q.b), qc(q.c), ra(r.a), rb(r.b), rc(r.c);
  const mpq_class e =
      pa * (qb * rc - qc * rb) - pb * (qa * rc - qc * ra) + pc * (qa * rb - qb * ra);
  return sgn(e);
}

int det2_sign(double a, double b, double c, double d) {
  const double p = a * d, q = b * c;
  const double det = p - q, mag = std::fabs(p) + std::fabs(q);
  if (std::isfinite(mag) && mag > 0x1p-900 && std::fabs(det) > 1e-15 * mag) return det > 0 ? 1 : -1;
  return sgn(mpq_class(a) * mpq_class(d) - mpq_class(b) * mpq_class(c));
}

}  // namespace

int side(const Line& l, const Line& i, const Line& j) {
  // l(v) - c_l = -det(i; j; l) / D with D = a_i b_j - a_j b_i.
  return -det3_sign(i, j, l) * det2_sign(i.a, i.b, j.a, j.b);
}

Polygon2::Polygon2(const Polytope& p) {
  // One coupled component: the plane of it and a phantom second one pinned at 0.
  const bool one = p.over.size() == 1;
  const Interval x = p.box[p.over[0]], y = one ? Interval{0, 0} : p.box[p.over[1]];
  // The box counter-clockwise: bottom, right, top, left edges; vertex k joins edge k - 1 and k.
  lines_ = {{0, -1, -y.lo}, {1, 0, x.hi}, {0, 1, y.hi}, {-1, 0, -x.lo}};
  vertices_ = {{3, 0, 0}, {0, 1, 1}, {1, 2, 2}, {2, 3, 3}};
  for (std::size_t f = 0; f < p.facets() && !vertices_.empty(); ++f) {
    const double* row = p.a.data() + f * (one ? 1 : 2);
    clip({row[0], one ? 0.0 : row[1], p.b(static_cast<Eigen::Index>(f))});
  }
}

bool Polygon2::beyond(const Line& l) const {
  for (const Vertex& v : vertices_)
    if (side(l, lines_[v.i], lines_[v.j]) > 0) return true;
  return false;
}

void Polygon2::clip(const Line& l) {
  const std::size_t n = vertices_.size();
  boost::container::small_vector<int, 8> s(n);
  bool any_out = false;
  for (std::size_t k = 0; k < n; ++k) {
    s[k] = side(l, lines_[vertices_[k].i], lines_[vertices_[k].j]);
    any_out = any_out || s[k] > 0;
  }
  if (!any_out) return;
  const auto li = static_cast<std::uint16_t>(lines_.size());
  lines_.push_back(l);
  boost::container::small_vector<Vertex, 8> out;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t k1 = (k + 1) % n;
    const Vertex& v = vertices_[k];
    if (s[k] <= 0) {
      // Leaving from a vertex on l: the polygon's edge runs along l to where it comes back.
      const bool along = s[k] == 0 && s[k1] > 0;
      out.push_back({v.i, v.j, along ? li : v.edge});
    }
    // The edge crosses l strictly: a new vertex where it does.
    if (s[k] < 0 && s[k1] > 0) out.push_back({v.edge, li, li});
    if (s[k] > 0 && s[k1] < 0) out.push_back({v.edge, li, v.edge});
  }
  vertices_ = std::move(out);
}

Interval Polygon2::bounds(int k) const {
  const double inf = std::numeric_limits<double>::infinity();
  Interval out{inf, -inf};
  for (const Vertex& v : vertices_) {
    const Line& i = lines_[v.i];
    const Line& j = lines_[v.j];
    // The coordinate: Cramer's rule in double, then the exact bracket around it, found by
    // testing the vertex against the lines x = t (or y = t).
    // On an axis line with a unit coefficient the coordinate is its bound, exactly.
    const auto on_axis = [k](const Line& l) {
      return k == 0 ? l.b == 0 && std::fabs(l.a) == 1 : l.a == 0 && std::fabs(l.b) == 1;
    };
    if (on_axis(i) || on_axis(j)) {
      const Line& l = on_axis(i) ? i : j;
      const double x = (k == 0 ? l.a : l.b) * l.c;
      out.lo = std::min(out.lo, x);
      out.hi = std::max(out.hi, x);
      continue;
    }
    const double d = i.a * j.b - j.a * i.b;
    double t = k == 0 ? (i.c * j.b - j.c * i.b) / d : (i.a * j.c - j.a * i.c) / d;
    if (!std::isfinite(t)) {
      const mpq_class dq = mpq_class(i.a) * j.b - mpq_class(j.a) * i.b;
      const mpq_class nq = k == 0 ? mpq_class(i.c) * j.b - mpq_class(j.c) * i.b
                                  : mpq_class(i.a) * j.c - mpq_class(j.a) * i.c;
      t = mpq_class(nq / dq).get_d();
    }
    auto at_most = [&](double u) {  // coordinate <= u
      return side(k == 0 ? Line{1, 0, u} : Line{0, 1, u}, i, j) <= 0;
    };
    // hi: the least double >= the coordinate; lo: hi itself when the coordinate is a double.
    double hi = t;
    if (at_most(hi)) {
      while (at_most(std::nextafter(hi, -inf)))
        hi = std::nextafter(hi, -inf);
    } else {
      while (!at_most(hi))
        hi = std::nextafter(hi, inf);
    }
    const bool exact = side(k == 0 ? Line{-1, 0, -hi} : Line{0, -1, -hi}, i, j) <= 0;
    const double lo = exact ? hi : std::nextafter(hi, -inf);
    out.lo = std::min(out.lo, lo);
    out.hi = std::max(out.hi, hi);
  }
  return out;
}

void Polygon2::vertex_lines(std::vector<std::pair<Line, Line>>& out) const {
  out.clear();
  for (const Vertex& v : vertices_)
    out.emplace_back(lines_[v.i], lines_[v.j]);
}

double Polygon2::area() const {
  boost::container::small_vector<std::pair<double, double>, 8> v;
  approximate(v);
  if (v.size() < 3) return 0;
  // The shoelace about the first vertex (better conditioned far from the origin).
  double twice = 0;
  for (std::size_t k = 1; k + 1 < v.size(); ++k) {
    const double px = v[k].first - v[0].first, py = v[k].second - v[0].second;
    const double qx = v[k + 1].first - v[0].first, qy = v[k + 1].second - v[0].second;
    twice += px * qy - qx * py;
  }
  return std::fabs(twice) / 2;
}

void Polygon2::approximate(
    boost::container::small_vector<std::pair<double, double>, 8>& out) const {
  out.clear();
  for (const Vertex& v : vertices_) {
    const Line& i = lines_[v.i];
    const Line& j = lines_[v.j];
    const double d = i.a * j.b - j.a * i.b;
    out.push_back({(i.c * j.b - j.c * i.b) / d, (i.a * j.c - j.a * i.c) / d});
  }
}

}  // namespace intervote::linear::detail
