#pragma once

#include "intervote/select/point_selector.hpp"

namespace intervote {

// The median of the hull, repaired into the region (its nearest point) if it falls outside.
class MedianSelector final : public PointSelector {
 public:
  std::string_view name() const override { return "median"; }
  std::optional<Point> select(const SelectionContext& ctx, Rng& rng) const override;
};

// Uniform in the region; falls back to the median when the region cannot be sampled.
class UniformSelector final : public PointSelector {
 public:
  std::string_view name() const override { return "uniform"; }
  std::optional<Point> select(const SelectionContext& ctx, Rng& rng) const override;
};

// The paper's "one of result": normal around the current value when it lies in the region
// (rejecting draws outside it, per component on a single box; after `budget` rejections, the
// current value itself), uniform
// otherwise.
class NormalCurrentSelector final : public PointSelector {
 public:
  NormalCurrentSelector(double sigma, int budget) : sigma_(sigma), budget_(budget) {}
  std::string_view name() const override { return "normal-current"; }
  std::optional<Point> select(const SelectionContext& ctx, Rng& rng) const override;

 private:
  double sigma_;
  int budget_;
};

// The region's point nearest the current action (the median without a current action).
class ClosestCurrentSelector final : public PointSelector {
 public:
  std::string_view name() const override { return "closest-current"; }
  std::optional<Point> select(const SelectionContext& ctx, Rng& rng) const override;
};

// The region's point nearest the winning proposer's preferred point: the midpoint of its
// proposal, the current value (or the hull's median) on components it is indifferent to.
class ProposerSelector final : public PointSelector {
 public:
  std::string_view name() const override { return "proposer"; }
  std::optional<Point> select(const SelectionContext& ctx, Rng& rng) const override;
};

// The deepest point: the candidate of the region farthest (in normalized distance) from every
// forbidden set of every behaviour's restrictions. Candidates are a grid of `grid` points per
// component over each cell of the region, plus each cell's centre, kept when inside the region;
// equal clearances go to the first candidate. Without restrictions, the median.
class ChebyshevSelector final : public PointSelector {
 public:
  explicit ChebyshevSelector(int grid = 9) : grid_(grid) {}
  std::string_view name() const override { return "chebyshev"; }
  std::optional<Point> select(const SelectionContext& ctx, Rng& rng) const override;

 private:
  int grid_;
};

}  // namespace intervote
