#pragma once

#include <span>
#include <vector>

#include "intervote/region/region.hpp"

namespace intervote {

// A union of closed boxes, pairwise disjoint up to their boundaries: the exact result of
// applying box restrictions to a box (docs/design.md §3.1–3.2).
class BoxRegion final : public Region {
 public:
  BoxRegion(std::shared_ptr<const Domain> domain, BoxList boxes);
  BoxRegion(std::shared_ptr<const Domain> domain, std::span<const Box> boxes)
      : BoxRegion(std::move(domain), BoxList(boxes.begin(), boxes.end())) {}
  BoxRegion(std::shared_ptr<const Domain> domain, Box box);

  const BoxList& boxes() const { return boxes_; }

  std::string_view kind() const override { return "box"; }
  bool empty() const override { return boxes_.empty(); }
  Box hull() const override;
  bool contains(const Point& x) const override;
  double measure() const override;
  std::size_t size() const override { return boxes_.size(); }
  bool is_box() const override { return boxes_.size() == 1; }
  RegionList pieces() const override;
  RegionList cells() const override;
  Verdict classify(const Box& b) const override;
  RegionPtr keep(const Box& k) const override;
  RegionPtr forbid(const Box& r) const override;
  std::optional<Point> sample(Rng& rng) const override;
  std::optional<Point> nearest(const Point& x) const override;
  RegionShape shape() const override;
  const BoxList* as_boxes() const override { return &boxes_; }

 private:
  BoxList boxes_;
};

}  // namespace intervote
