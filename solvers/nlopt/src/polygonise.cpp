#include "intervote/nlopt/polygonise.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "intervote/error.hpp"

namespace intervote::nlopt {

namespace {

using Id = std::uint64_t;

class Grid {
 public:
  Grid(const PredicateRestriction& r, std::size_t i, std::size_t j, const Box& b, double tolerance)
      : r_(r), i_(i), j_(j), x_(b.size()) {
    const Domain& d = r.domain();
    for (std::size_t k = 0; k < b.size(); ++k)
      x_[k] = b[k].lo;
    const double tol = std::clamp(tolerance, 1.0 / 4096, 1.0);
    for (int axis = 0; axis < 2; ++axis) {
      const std::size_t c = axis == 0 ? i : j;
      const double w = width(d[c], b[c]);
      const auto n = static_cast<std::size_t>(std::ceil(1.0 / tol - 1e-9));
      std::vector<double>& line = axis == 0 ? xs_ : ys_;
      line.resize(n + 1);
      for (std::size_t k = 0; k <= n; ++k)
        line[k] = b[c].lo + w * (static_cast<double>(k) / static_cast<double>(n));
      line[n] = b[c].lo + w;  // exactly the upper end (b_c.hi on a linear component)
    }
    na_ = xs_.size() - 1;
    nb_ = ys_.size() - 1;
    in_.resize((na_ + 1) * (nb_ + 1));
    for (std::size_t a = 0; a <= na_; ++a)
      for (std::size_t c = 0; c <= nb_; ++c)
        in_[a * (nb_ + 1) + c] = admitted({xs_[a], ys_[c]});
  }

  std::size_t na() const { return na_; }
  std::size_t nb() const { return nb_; }
  bool in(std::size_t a, std::size_t c) const { return in_[a * (nb_ + 1) + c]; }
  Vertex corner_xy(std::size_t a, std::size_t c) const { return {xs_[a], ys_[c]}; }

  bool admitted(const Vertex& p) const {
    x_[i_] = p[0];
    x_[j_] = p[1];
    return r_.g(std::span<const double>(x_.data(), x_.size())) <= 0;
  }

  // Ids: corners, then edges along i ("horizontal"), then edges along j ("vertical").
  Id corner(std::size_t a, std::size_t c) const { return a * (nb_ + 1) + c; }
  Id horizontal(std::size_t a, std::size_t c) const {
    return (na_ + 1) * (nb_ + 1) + a * (nb_ + 1) + c;
  }
  Id vertical(std::size_t a, std::size_t c) const {
    return (na_ + 1) * (nb_ + 1) + na_ * (nb_ + 1) + a * nb_ + c;
  }

  // The boundary's crossing of the edge from p (admitted or not) to q (the other state).
  Vertex crossing(Vertex p, Vertex q, bool p_in) const {
    for (int step = 0; step < 20; ++step) {
      const Vertex m{p[0] + (q[0] - p[0]) / 2, p[1] + (q[1] - p[1]) / 2};
      (admitted(m) == p_in ? p : q) = m;
    }
    return {p[0] + (q[0] - p[0]) / 2, p[1] + (q[1] - p[1]) / 2};
  }

 private:
  const PredicateRestriction& r_;
  std::size_t i_, j_;
  mutable Point x_;
  std::vector<double> xs_, ys_;
  std::size_t na_ = 0, nb_ = 0;
  std::vector<bool> in_;
};

class Tracer {
 public:
  explicit Tracer(const Grid& g) : g_(g) {}

  void cells() {
    for (std::size_t a = 0; a < g_.na(); ++a)
      for (std::size_t c = 0; c < g_.nb(); ++c)
        cell(a, c);
  }

  // The inside stretches of the box's border, counter-clockwise.
  void border() {
    const std::size_t na = g_.na(), nb = g_.nb();
    for (std::size_t a = 0; a < na; ++a)
      border_edge(a, 0, a + 1, 0, g_.horizontal(a, 0));
    for (std::size_t c = 0; c < nb; ++c)
      border_edge(na, c, na, c + 1, g_.vertical(na, c));
    for (std::size_t a = na; a > 0; --a)
      border_edge(a, nb, a - 1, nb, g_.horizontal(a - 1, nb));
    for (std::size_t c = nb; c > 0; --c)
      border_edge(0, c, 0, c - 1, g_.vertical(0, c - 1));
  }

  std::vector<Ring> rings() const {
    std::vector<Id> starts;
    starts.reserve(next_.size());
    for (const auto& [from, to] : next_)
      starts.push_back(from);
    std::sort(starts.begin(), starts.end());
    std::unordered_map<Id, bool> seen;
    std::vector<Ring> out;
    for (Id s : starts) {
      if (seen[s]) continue;
      Ring ring;
      for (Id v = s; !seen[v];) {
        seen[v] = true;
        ring.push_back(position(v));
        const auto it = next_.find(v);
        if (it == next_.end()) break;  // cannot happen: every node has a successor
        v = it->second;
      }
      out.push_back(simplify(ring));
    }
    return out;
  }

 private:
  struct Event {
    Id id;
    bool exit;  // walking counter-clockwise, the set is left here
  };

  void cell(std::size_t a, std::size_t c) {
    const bool in[4] = {g_.in(a, c), g_.in(a + 1, c), g_.in(a + 1, c + 1), g_.in(a, c + 1)};
    const Vertex p[4] = {g_.corner_xy(a, c), g_.corner_xy(a + 1, c), g_.corner_xy(a + 1, c + 1),
                         g_.corner_xy(a, c + 1)};
    const Id edge[4] = {g_.horizontal(a, c), g_.vertical(a + 1, c), g_.horizontal(a, c + 1),
                        g_.vertical(a, c)};
    Event ev[4];
    int n = 0;
    for (int k = 0; k < 4; ++k) {
      const int l = (k + 1) % 4;
      if (in[k] == in[l]) continue;
      locate(edge[k], p[k], p[l], in[k]);
      ev[n++] = {edge[k], in[k]};
    }
    if (n == 2) {
      link(ev[0].exit ? ev[0].id : ev[1].id, ev[0].exit ? ev[1].id : ev[0].id);
      return;
    }
    if (n != 4) return;
    // Saddle: the centre decides whether the two admitted corners are joined.
    const Vertex centre{(p[0][0] + p[2][0]) / 2, (p[0][1] + p[2][1]) / 2};
    const bool joined = g_.admitted(centre);
    for (int k = 0; k < 4; ++k) {
      if (!ev[k].exit) continue;
      link(ev[k].id, ev[(k + (joined ? 1 : 3)) % 4].id);
    }
  }

  void border_edge(std::size_t a0, std::size_t c0, std::size_t a1, std::size_t c1, Id edge) {
    const bool p = g_.in(a0, c0), q = g_.in(a1, c1);
    const Id from = g_.corner(a0, c0), to = g_.corner(a1, c1);
    if (p) corners_.emplace(from, g_.corner_xy(a0, c0));
    if (q) corners_.emplace(to, g_.corner_xy(a1, c1));
    if (p && q) link(from, to);
    if (p && !q) link(from, edge);
    if (!p && q) link(edge, to);
  }

  // The crossing point of an edge, computed once (both cells and the border share it).
  void locate(Id edge, const Vertex& p, const Vertex& q, bool p_in) {
    if (crossings_.count(edge)) return;
    // Bisect from the edge's first corner in grid order so both neighbours get the same point.
    const bool forward = p[0] < q[0] || (p[0] == q[0] && p[1] < q[1]);
    crossings_.emplace(edge, forward ? g_.crossing(p, q, p_in) : g_.crossing(q, p, !p_in));
  }

  void link(Id from, Id to) { next_[from] = to; }

  Vertex position(Id v) const {
    const auto it = crossings_.find(v);
    return it != crossings_.end() ? it->second : corners_.at(v);
  }

  // Drops vertices in the middle of an axis-parallel run (border and grid-line stretches).
  static Ring simplify(const Ring& ring) {
    auto run = [](const Vertex& u, const Vertex& v, const Vertex& w) {
      return (u[0] == v[0] && v[0] == w[0]) || (u[1] == v[1] && v[1] == w[1]);
    };
    Ring out;
    for (const Vertex& v : ring) {
      while (out.size() >= 2 && run(out[out.size() - 2], out.back(), v))
        out.pop_back();
      out.push_back(v);
    }
    while (out.size() > 3 && run(out[out.size() - 2], out.back(), out.front()))
      out.pop_back();
    while (out.size() > 3 && run(out.back(), out[0], out[1]))
      out.erase(out.begin());
    return out;
  }

  const Grid& g_;
  std::unordered_map<Id, Id> next_;
  std::unordered_map<Id, Vertex> crossings_;
  std::unordered_map<Id, Vertex> corners_;
};

double signed_area(const Ring& r) {
  double s = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const Vertex& p = r[k];
    const Vertex& q = r[(k + 1) % r.size()];
    s += p[0] * q[1] - q[0] * p[1];
  }
  return s / 2;
}

bool inside_ring(const Ring& r, const Vertex& p) {
  bool in = false;
  for (std::size_t k = 0, l = r.size() - 1; k < r.size(); l = k++) {
    const Vertex& a = r[k];
    const Vertex& b = r[l];
    if ((a[1] > p[1]) != (b[1] > p[1]) &&
        p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0])
      in = !in;
  }
  return in;
}

}  // namespace

std::vector<Polygon> polygonise(const PredicateRestriction& r, std::size_t i, std::size_t j,
                                const Box& b, double tolerance) {
  const Domain& d = r.domain();
  const std::string field = "polygonise";
  if (b.size() != d.size() || !valid_box(d, b, /*within_domain=*/false))
    throw InputError(field, "the box does not fit the restriction's domain");
  if (i >= d.size() || j >= d.size() || i == j)
    throw InputError(field, "two different components of the domain are needed");
  if (!(width(d[i], b[i]) > 0) || !(width(d[j], b[j]) > 0))
    throw InputError(field, "the box must have positive width on both components");
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw InputError(field, "the tolerance must be positive");
  for (std::size_t k : r.reads())
    if (k != i && k != j && !b[k].degenerate())
      throw InputError(field,
                       "the restriction reads '" + d[k].name + "', which is not fixed in the box");
  const Grid grid(r, i, j, b, tolerance);
  Tracer tracer(grid);
  tracer.cells();
  tracer.border();
  std::vector<Polygon> polygons;
  std::vector<Ring> holes;
  for (Ring& ring : tracer.rings()) {
    if (ring.size() < 3) continue;
    const double a = signed_area(ring);
    if (a > 0)
      polygons.push_back({std::move(ring), {}});
    else if (a < 0)
      holes.push_back(std::move(ring));
  }
  for (Ring& h : holes) {
    // The smallest outer ring around the hole (rings never cross, so one vertex decides).
    Polygon* best = nullptr;
    double best_area = 0;
    for (Polygon& p : polygons) {
      const double a = signed_area(p.outer);
      if (inside_ring(p.outer, h.front()) && (best == nullptr || a < best_area)) {
        best = &p;
        best_area = a;
      }
    }
    if (best != nullptr) best->holes.push_back(std::move(h));
  }
  return polygons;
}

double area(const std::vector<Polygon>& polygons) {
  double s = 0;
  for (const Polygon& p : polygons) {
    s += signed_area(p.outer);
    for (const Ring& h : p.holes)
      s += signed_area(h);  // negative
  }
  return s;
}

bool contains(const std::vector<Polygon>& polygons, const Vertex& p) {
  for (const Polygon& poly : polygons) {
    if (!inside_ring(poly.outer, p)) continue;
    bool in_hole = false;
    for (const Ring& h : poly.holes)
      in_hole = in_hole || inside_ring(h, p);
    if (!in_hole) return true;
  }
  return false;
}

}  // namespace intervote::nlopt
