#include "intervote/box_region.hpp"

#include <algorithm>
#include <vector>

#include "intervote/connected.hpp"
#include "intervote/random.hpp"
#include "intervote/restriction.hpp"

namespace intervote {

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
BoxList without_repeated_faces(const Domain& d, const BoxList& boxes,
                               const std::vector<bool>& face) {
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

BoxRegion::BoxRegion(std::shared_ptr<const Domain> domain, BoxList boxes)
    : Region(std::move(domain)), boxes_(std::move(boxes)) {
  std::sort(boxes_.begin(), boxes_.end(), canonical_less);
}

BoxRegion::BoxRegion(std::shared_ptr<const Domain> domain, Box box)
    : Region(std::move(domain)), boxes_{std::move(box)} {}

Box BoxRegion::hull() const {
  return intervote::hull(domain(), boxes_);
}

bool BoxRegion::contains(const Point& x) const {
  for (const Box& b : boxes_)
    if (intervote::contains(domain(), b, x)) return true;
  return false;
}

double BoxRegion::measure() const {
  double m = 0;
  for (const Box& b : boxes_)
    m += volume(domain(), b);
  return m;
}

RegionList BoxRegion::pieces() const {
  if (boxes_.size() == 1) return cells();
  // Closed boxes that share a point belong to one connected piece.
  const auto groups = connected_groups(boxes_.size(), [&](std::size_t i, std::size_t j) {
    return intersects(domain(), boxes_[i], boxes_[j]);
  });
  RegionList out;
  out.reserve(groups.size());
  for (const auto& g : groups) {
    BoxList boxes;
    for (std::size_t i : g)
      boxes.push_back(boxes_[i]);
    out.push_back(std::make_shared<BoxRegion>(domain_ptr(), std::move(boxes)));
  }
  std::stable_sort(out.begin(), out.end(), [](const RegionPtr& a, const RegionPtr& b) {
    return canonical_less(a->hull(), b->hull());
  });
  return out;
}

RegionList BoxRegion::cells() const {
  if (boxes_.size() == 1)
    if (RegionPtr self = shared_self()) return {self};
  RegionList out;
  out.reserve(boxes_.size());
  for (const Box& b : boxes_)
    out.push_back(std::make_shared<BoxRegion>(domain_ptr(), b));
  return out;
}

Verdict BoxRegion::classify(const Box& b) const {
  bool meets = false;
  for (const Box& own : boxes_) {
    if (inside(domain(), b, own)) return Verdict::inside;
    meets = meets || cuts(domain(), b, own);
  }
  // Inside the union but in no single box is left undecided: a paving bisects it.
  return meets ? Verdict::boundary : Verdict::outside;
}

RegionPtr BoxRegion::keep(const Box& k) const {
  bool all_inside = true;
  for (const Box& b : boxes_)
    all_inside = all_inside && inside(domain(), b, k);
  if (all_inside)
    if (RegionPtr self = shared_self()) return self;
  BoxList out;
  std::vector<bool> face;
  bool any_face = false;
  for (const Box& b : boxes_) {
    const std::size_t first = out.size();
    intersect(domain(), b, k, out);
    for (std::size_t i = first; i < out.size(); ++i) {
      face.push_back(face_slice(domain(), b, out[i]));
      any_face = any_face || face.back();
    }
  }
  if (any_face && out.size() > 1) out = without_repeated_faces(domain(), out, face);
  return std::make_shared<BoxRegion>(domain_ptr(), std::move(out));
}

RegionPtr BoxRegion::forbid(const Box& r) const {
  bool any_cut = false;
  for (const Box& b : boxes_)
    any_cut = any_cut || cuts(domain(), b, r);
  if (!any_cut)
    if (RegionPtr self = shared_self()) return self;
  BoxList out;
  for (const Box& b : boxes_)
    subtract(domain(), b, r, out);
  return std::make_shared<BoxRegion>(domain_ptr(), std::move(out));
}

std::optional<Point> BoxRegion::sample(Rng& rng) const {
  if (boxes_.empty()) return std::nullopt;
  // Uniform over the boxes of highest dimension, by their volume in that dimension (the boxes
  // overlap only on boundaries, so the draw is uniform on the union).
  std::size_t top = 0;
  for (const Box& b : boxes_)
    top = std::max(top, dimension(b));
  std::vector<double> weight(boxes_.size(), 0.0);
  double total = 0;
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    if (dimension(boxes_[i]) != top) continue;
    double w = 1;
    for (std::size_t c = 0; c < boxes_[i].size(); ++c)
      if (!boxes_[i][c].degenerate()) w *= width(domain()[c], boxes_[i][c]);
    weight[i] = w;
    total += w;
  }
  std::size_t pick = boxes_.size() - 1;
  double u = rng.uniform() * total;
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    if (weight[i] == 0) continue;
    pick = i;
    if (u < weight[i]) break;
    u -= weight[i];
  }
  const Box& b = boxes_[pick];
  Point p(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Component& c = domain()[i];
    if (b[i].degenerate()) {
      p[i] = b[i].lo;
    } else if (c.circular) {
      p[i] = wrap(c, rng.uniform(b[i].lo, b[i].lo + width(c, b[i])));
    } else {
      p[i] = std::min(rng.uniform(b[i].lo, b[i].hi), b[i].hi);  // lo + (hi - lo) u may round up
    }
  }
  return p;
}

std::optional<Point> BoxRegion::nearest(const Point& x) const {
  std::optional<Point> best;
  double best_d = 0;
  for (const Box& b : boxes_) {
    Point p = intervote::nearest(domain(), b, x);
    const double dist = normalized_distance(domain(), p, x);
    if (!best || dist < best_d) {
      best = std::move(p);
      best_d = dist;
    }
  }
  return best;
}

}  // namespace intervote
