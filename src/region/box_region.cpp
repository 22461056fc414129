#include "intervote/region/box_region.hpp"

#include <algorithm>

#include "intervote/random.hpp"
#include "intervote/region/connected.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote {

BoxRegion::BoxRegion(std::shared_ptr<const Domain> domain, BoxList boxes)
    : Region(std::move(domain)), boxes_(std::move(boxes)) {
  sort_canonical(boxes_);
}

BoxRegion::BoxRegion(std::shared_ptr<const Domain> domain, Box box)
    : Region(std::move(domain)), boxes_{std::move(box)} {}

Box BoxRegion::hull() const {
  return intervote::hull(domain(), boxes_);
}

bool BoxRegion::contains(const Point& x) const {
  return intervote::contains(domain(), as_span(boxes_), x);
}

double BoxRegion::measure() const {
  double m = 0;
  for (const Box& b : boxes_)
    m += volume(domain(), b);
  return m;
}

RegionList BoxRegion::pieces() const {
  if (boxes_.size() == 1) return cells();
  // Closed boxes that share a point belong to one connected piece: each box is its own hull.
  const auto groups =
      connected_groups(domain(), as_span(boxes_), [](std::size_t, std::size_t) { return true; });
  // One piece: the region itself (its boxes are already in canonical order).
  if (groups.size() == 1)
    if (RegionPtr self = shared_self()) return {self};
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
  BoxList out;
  if (!keep_boxes(domain(), as_span(boxes_), k, out)) {
    if (RegionPtr self = shared_self()) return self;
    out = boxes_;
  }
  return std::make_shared<BoxRegion>(domain_ptr(), std::move(out));
}

RegionPtr BoxRegion::forbid(const Box& r) const {
  BoxList out;
  if (!forbid_boxes(domain(), as_span(boxes_), r, out)) {
    if (RegionPtr self = shared_self()) return self;
    out = boxes_;
  }
  return std::make_shared<BoxRegion>(domain_ptr(), std::move(out));
}

std::optional<Point> BoxRegion::sample(Rng& rng) const {
  if (boxes_.empty()) return std::nullopt;
  // Uniform over the boxes of highest dimension, by their volume in that dimension (the boxes
  // overlap only on boundaries, so the draw is uniform on the union).
  std::size_t top = 0;
  for (const Box& b : boxes_)
    top = std::max(top, dimension(b));
  boost::container::small_vector<double, 32> weight(boxes_.size(), 0.0);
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
  if (boxes_.empty()) return std::nullopt;
  return intervote::nearest(domain(), boxes_[nearest_box(domain(), as_span(boxes_), x)], x);
}

}  // namespace intervote
