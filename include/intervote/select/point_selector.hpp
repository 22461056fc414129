#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/pipeline/alternative.hpp"
#include "intervote/pipeline/behavior.hpp"
#include "intervote/vote/measure.hpp"
#include "intervote/region/region.hpp"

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
};

class PointSelector;

struct SelectOptions {
  std::string method = "median";
  // A selector made elsewhere (a solver's, e.g. intervote::nlopt's consensus): used instead of
  // `method` when set.
  std::shared_ptr<const PointSelector> custom;
  // normal-current: standard deviation as a fraction of each component's width.
  double sigma = 0.1;
  // Draws allowed to rejection sampling before the documented fallback.
  int budget = 1000;
};

// Turns the winning region into one action, a point inside the exact region (docs/design.md §3.7).
class PointSelector {
 public:
  virtual ~PointSelector() = default;
  virtual std::string_view name() const = 0;
  // A point of ctx.region, or nullopt if the region is empty.
  virtual std::optional<Point> select(const SelectionContext& ctx, Rng& rng) const = 0;
};

// median | uniform | normal-current | closest-current | proposer | chebyshev; throws InputError
// on `field`.
std::unique_ptr<PointSelector> make_point_selector(const SelectOptions& o,
                                                   const std::string& field = "select");
// The names make_point_selector knows.
std::vector<std::string_view> point_selector_names();

}  // namespace intervote
