#pragma once

#include <cstdint>

#include "intervote/error.hpp"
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
// current value itself), uniform otherwise. Centred per `centre`: "point" (the paper's literal
// reading) tests the current action as a point, so a current speed outside a winner's speed
// interval redraws the heading uniformly too; "component" centres each component on its
// current value when that lies in the region's hull on that component and draws the others
// uniformly there (rejecting points outside a region that is not one box; after `budget`
// rejections, a uniform point of the region).
class NormalCurrentSelector final : public PointSelector {
 public:
  static constexpr double kDefaultSigma = 0.1;
  static constexpr int kDefaultBudget = 1000;
  enum class Centre { point, component };
  // Throws InputError on "sigma" unless it is a positive finite number, on "budget" unless it
  // is in [1, 1e9], on "centre" unless it is "point" or "component".
  explicit NormalCurrentSelector(double sigma = kDefaultSigma, std::int64_t budget = kDefaultBudget,
                                 std::string_view centre = "point");
  std::string_view name() const override { return "normal-current"; }
  Parameters parameters() const override {
    return {{"sigma", sigma_},
            {"budget", std::int64_t{budget_}},
            {"centre", std::string(centre_ == Centre::point ? "point" : "component")}};
  }
  std::optional<Point> select(const SelectionContext& ctx, Rng& rng) const override;

 private:
  std::optional<Point> select_per_component(const SelectionContext& ctx, Rng& rng) const;

  double sigma_;
  int budget_;
  Centre centre_ = Centre::point;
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
  // Throws InputError on "grid" unless it is in [1, 100] (grid^n candidates a cell).
  static constexpr int kDefaultGrid = 9;
  explicit ChebyshevSelector(std::int64_t grid = kDefaultGrid) : grid_(static_cast<int>(grid)) {
    if (grid < 1 || grid > 100) throw InputError("grid", "must be in [1, 100]");
  }
  std::string_view name() const override { return "chebyshev"; }
  Parameters parameters() const override { return {{"grid", std::int64_t{grid_}}}; }
  std::optional<Point> select(const SelectionContext& ctx, Rng& rng) const override;

 private:
  int grid_;
};

}  // namespace intervote
