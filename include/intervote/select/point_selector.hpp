#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/parameters.hpp"
#include "intervote/pipeline/alternative.hpp"
#include "intervote/pipeline/behavior.hpp"
#include "intervote/region/median.hpp"
#include "intervote/region/region.hpp"
#include "intervote/vote/measure.hpp"

namespace intervote {

class Rng;

// What a point selector sees: the exact winning region and the proposals the vote used.
struct SelectionContext {
  const Region& region;  // the exact winning region
  const Box& hull;       // its interval hull
  std::size_t proposer;  // index of the behaviour that proposed the winner
  // proposals[b]: behaviour b's proposals as the vote used them (after the method's transforms).
  const std::vector<std::vector<Alternative>>& proposals;
  const std::optional<Point>& current;  // the current action, if known
  const PreferenceOptions& preference;
  const std::vector<Behavior>& behaviors;  // with their restrictions
  // What a median takes on a component the region spans whole on a circle (Options).
  WholeCircleMedian median_whole_circle = WholeCircleMedian::midpoint;
};

// Turns the winning region into one action, a point inside the exact region (docs/design.md §3.7).
class PointSelector {
 public:
  virtual ~PointSelector() = default;
  virtual std::string_view name() const = 0;
  // The selector's parameters as its constructor took them (e.g. sigma = 0.1), by the names a
  // registry builds it from; none by default.
  virtual Parameters parameters() const { return {}; }
  // A point of ctx.region, or nullopt if the region is empty.
  virtual std::optional<Point> select(const SelectionContext& ctx, Rng& rng) const = 0;
};

}  // namespace intervote
