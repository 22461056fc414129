#include "intervote/geometry/box.hpp"

#include <cmath>

#include "intervote/error.hpp"

namespace intervote {

namespace {

// The reason a box is invalid on component i, or nullptr.
const char* box_problem(const Component& c, const Interval& v, bool within_domain) {
  if (!std::isfinite(v.lo) || !std::isfinite(v.hi)) return "bounds must be finite numbers";
  if (c.circular) {
    if (v.lo < c.min || v.lo >= c.max || v.hi < c.min || v.hi > c.max)
      return "an arc is stored with lo in [min, max) and hi in [min, max]";
  } else if (v.lo > v.hi) {
    return "lo > hi on a linear component";
  } else if (within_domain && (v.lo < c.min || v.hi > c.max)) {
    return "outside the domain";
  }
  return nullptr;
}

// An arc that ends at the seam written with hi = max, as the interval operations write it:
// [350, 0] and [350, 360] are the same set.
Interval seam_as_max(const Component& c, Interval v) {
  if (c.circular && v.hi == c.min && v.lo != c.min) v.hi = c.max;
  return v;
}

}  // namespace

bool valid_box(const Domain& d, const Box& b, bool within_domain) {
  if (b.size() != d.size()) return false;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (box_problem(d[i], b[i], within_domain)) return false;
  return true;
}

void check_box(const Domain& d, const Box& b, bool within_domain, const std::string& field) {
  if (b.size() != d.size())
    throw InputError(field, "has " + std::to_string(b.size()) + " components, the domain " +
                                std::to_string(d.size()));
  for (std::size_t i = 0; i < d.size(); ++i)
    if (const char* problem = box_problem(d[i], b[i], within_domain))
      throw InputError(field + "." + d[i].name, problem);
}

Box whole(const Domain& d) {
  Box b;
  b.reserve(d.size());
  for (const Component& c : d.components())
    b.push_back(whole(c));
  return b;
}

bool contains(const Domain& d, const Box& b, const Point& x) {
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!contains(d[i], b[i], x[i])) return false;
  return true;
}

bool intersects(const Domain& d, const Box& a, const Box& b) {
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!intersects(d[i], a[i], b[i])) return false;
  return true;
}

double volume(const Domain& d, const Box& b) {
  double v = 1;
  for (std::size_t i = 0; i < d.size(); ++i)
    v *= width(d[i], b[i]);
  return v;
}

std::size_t dimension(const Box& b) {
  std::size_t n = 0;
  for (const Interval& s : b)
    n += s.degenerate() ? 0 : 1;
  return n;
}

Point midpoint(const Domain& d, const Box& b) {
  Point p(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    p[i] = midpoint(d[i], b[i]);
  return p;
}

Point nearest(const Domain& d, const Box& b, const Point& x) {
  Point p(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    p[i] = nearest(d[i], b[i], x[i]);
  return p;
}

void for_each_grid_point(const Domain& d, const Box& b, int n,
                         const std::function<void(const Point&)>& f) {
  std::vector<int> at(d.size(), 0);
  Point p(d.size());
  for (bool more = true; more;) {
    for (std::size_t i = 0; i < d.size(); ++i) {
      const double t = n > 1 ? static_cast<double>(at[i]) / (n - 1) : 0.5;
      p[i] = wrap(d[i], b[i].lo + t * width(d[i], b[i]));
    }
    f(p);
    more = false;
    for (std::size_t i = d.size(); i-- > 0;) {
      if (b[i].degenerate() || ++at[i] >= n) {
        at[i] = 0;
        continue;
      }
      more = true;
      break;
    }
  }
}

bool contains(const Domain& d, std::span<const Box> boxes, const Point& x) {
  for (const Box& b : boxes)
    if (contains(d, b, x)) return true;
  return false;
}

std::size_t nearest_box(const Domain& d, std::span<const Box> boxes, const Point& x) {
  // Distances first: only the nearest point is made.
  std::size_t best = 0;
  double best_d = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const double dist = normalized_distance(d, boxes[i], x);
    if (i == 0 || dist < best_d) {
      best = i;
      best_d = dist;
    }
  }
  return best;
}

double normalized_distance(const Domain& d, const Point& a, const Point& b) {
  double s = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double t = distance(d[i], a[i], b[i]) / d[i].width();
    s += t * t;
  }
  return std::sqrt(s);
}

double normalized_distance(const Domain& d, const Box& b, const Point& x) {
  double s = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double t = distance(d[i], nearest(d[i], b[i], x[i]), x[i]) / d[i].width();
    s += t * t;
  }
  return std::sqrt(s);
}

namespace {

// Peels `a` (already narrowed to r's slab on components < i) along component i.
void peel(const Domain& d, const Box& r, Box& a, std::size_t i, BoxList& out) {
  if (i == d.size()) return;  // inside r on every component: removed
  IntervalList outside, inside;
  difference(d[i], a[i], r[i], outside, inside);
  if (inside.empty()) {
    out.push_back(a);  // misses r: all of it stays
    return;
  }
  const Interval saved = a[i];
  for (const Interval& s : outside) {
    a[i] = s;
    out.push_back(a);
  }
  for (const Interval& s : inside) {
    // A degenerate slab of a non-degenerate interval lies in the closure of the parts outside.
    if (s.degenerate() && !saved.degenerate()) continue;
    a[i] = s;
    peel(d, r, a, i + 1, out);
  }
  a[i] = saved;
}

void intersect_from(const Domain& d, const Box& k, Box& a, std::size_t i, BoxList& out) {
  if (i == d.size()) {
    out.push_back(a);
    return;
  }
  IntervalList parts;
  intersection(d[i], a[i], k[i], parts);
  const Interval saved = a[i];
  for (const Interval& s : parts) {
    a[i] = s;
    intersect_from(d, k, a, i + 1, out);
  }
  a[i] = saved;
}

}  // namespace

bool cuts(const Domain& d, const Box& a, const Box& r) {
  for (std::size_t i = 0; i < d.size(); ++i) {
    IntervalList meet;
    intersection(d[i], a[i], r[i], meet);
    bool thick = false;
    for (const Interval& s : meet)
      thick = thick || !s.degenerate() || a[i].degenerate();
    if (!thick) return false;
  }
  return true;
}

bool inside(const Domain& d, const Box& a, const Box& k) {
  // a ⊂ k exactly when, on every component, a ∩ k is a itself.
  for (std::size_t i = 0; i < d.size(); ++i) {
    IntervalList meet;
    intersection(d[i], a[i], k[i], meet);
    if (meet.size() != 1 || !(seam_as_max(d[i], meet.front()) == seam_as_max(d[i], a[i])))
      return false;
  }
  return true;
}

void subtract(const Domain& d, const Box& a, const Box& r, BoxList& out) {
  // Without this, a restriction that misses a on a later component would still cut a into
  // slabs along the earlier ones.
  if (!cuts(d, a, r)) {
    out.push_back(a);
    return;
  }
  Box work = a;
  peel(d, r, work, 0, out);
}

bool forbid_boxes(const Domain& d, std::span<const Box> boxes, const Box& r, BoxList& out) {
  // Which boxes r cuts, tested once (subtract would test again).
  boost::container::small_vector<bool, 32> cut(boxes.size(), false);
  bool any_cut = false;
  for (std::size_t k = 0; k < boxes.size(); ++k)
    any_cut = (cut[k] = cuts(d, boxes[k], r)) || any_cut;
  if (!any_cut) return false;
  out.clear();
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    if (!cut[k]) {
      out.push_back(boxes[k]);
      continue;
    }
    Box work = boxes[k];
    peel(d, r, work, 0, out);
  }
  return true;
}

void intersect(const Domain& d, const Box& a, const Box& k, BoxList& out) {
  Box work = a;
  intersect_from(d, k, work, 0, out);
}

Box hull(const Domain& d, std::span<const Box> boxes) {
  if (boxes.size() == 1) return boxes.front();
  Box h(d.size());
  boost::container::small_vector<Interval, 32> parts;  // one component of every box
  for (std::size_t i = 0; i < d.size(); ++i) {
    parts.clear();
    for (const Box& b : boxes)
      parts.push_back(b[i]);
    h[i] = hull(d[i], std::span<const Interval>(parts.data(), parts.size()));
  }
  return h;
}

void sort_canonical(BoxList& boxes) {
  if (!std::is_sorted(boxes.begin(), boxes.end(), canonical_less))
    std::sort(boxes.begin(), boxes.end(), canonical_less);
}

bool canonical_less(const Box& a, const Box& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].lo != b[i].lo) return a[i].lo < b[i].lo;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].hi != b[i].hi) return a[i].hi < b[i].hi;
  return false;
}

namespace {

// Whether s, a box of a ∩ k, lost a dimension of a at one of a's faces: the box across that face
// (a's neighbour in the region) may give the same face, or hold it already.
bool face_slice(const Domain& d, const Box& a, const Box& s) {
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (a[i].degenerate() || !s[i].degenerate()) continue;
    const double v = wrap(d[i], s[i].lo);
    if (v == wrap(d[i], a[i].lo) || v == wrap(d[i], a[i].hi)) return true;
  }
  return false;
}

// Keeps the boxes' relative interiors disjoint: each face slice loses what the other boxes, and
// the face slices kept before it, already hold (the set is unchanged).
BoxList without_repeated_faces(const Domain& d, const BoxList& boxes, std::span<const bool> face) {
  BoxList kept;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (!face[i]) kept.push_back(boxes[i]);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (!face[i]) continue;
    BoxList rest{boxes[i]};
    const std::size_t n = kept.size();
    for (std::size_t j = 0; j < n && !rest.empty(); ++j) {
      BoxList next;
      for (const Box& p : rest)
        subtract(d, p, kept[j], next);
      rest = std::move(next);
    }
    kept.insert(kept.end(), rest.begin(), rest.end());
  }
  return kept;
}

}  // namespace

bool keep_boxes(const Domain& d, std::span<const Box> boxes, const Box& k, BoxList& out) {
  bool all_inside = true;
  for (const Box& b : boxes)
    all_inside = all_inside && inside(d, b, k);
  if (all_inside) return false;
  out.clear();
  // Slices at a face two boxes share would both be given: mark them (found by fuzzing).
  boost::container::small_vector<bool, 32> face;
  bool any_face = false;
  for (const Box& b : boxes) {
    const std::size_t first = out.size();
    intersect(d, b, k, out);
    for (std::size_t i = first; i < out.size(); ++i) {
      face.push_back(face_slice(d, b, out[i]));
      any_face = any_face || face.back();
    }
  }
  if (any_face && out.size() > 1)
    out = without_repeated_faces(d, out, std::span<const bool>(face.data(), face.size()));
  return true;
}

}  // namespace intervote
