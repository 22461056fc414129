#pragma once

#include <optional>
#include <span>

#include "intervote/geometry/box.hpp"
#include "intervote/region/region.hpp"

namespace intervote {

// What a median (the before-vote transform, the median selector) takes on a component the
// region spans whole on a circle: the arc's midpoint, which for the whole circle [min, max] is
// min + P/2 (a heading of 180, the paper's literal reading), or the current value there (the
// current action's, when there is one).
enum class WholeCircleMedian { midpoint, current };

// The median of a set: the midpoint of its hull on every component (along the arc on a circle),
// repaired into the set — the set's nearest point to it — when the set does not hold it (a set
// that is not convex). What the median-before transform and the median point selector choose.

// With `whole_circle`, a circular component whose hull is the whole circle takes that point's
// value instead of the midpoint (WholeCircleMedian::current), before the repair.

// The median of region r, or nullopt when r holds no point it can give (empty, or an
// undecided paved piece).
std::optional<Point> median_point(const Region& r);
// The same, with r's hull already at hand.
std::optional<Point> median_point(const Region& r, const Box& hull,
                                  const Point* whole_circle = nullptr);
// The median of a union of boxes with hull `hull`, into m (its storage reused: no allocation once
// m has the domain's size); false when there are no boxes.
bool median_point(const Domain& d, std::span<const Box> boxes, const Box& hull, Point& m,
                  const Point* whole_circle = nullptr);

}  // namespace intervote
