#pragma once

#include <optional>
#include <span>

#include "intervote/geometry/box.hpp"
#include "intervote/region/region.hpp"

namespace intervote {

// The median of a set: the midpoint of its hull on every component (along the arc on a circle),
// repaired into the set — the set's nearest point to it — when the set does not hold it (a set
// that is not convex). What the median-before transform and the median point selector choose.

// The median of region r, or nullopt when r holds no point it can give (empty, or an
// undecided paved piece).
std::optional<Point> median_point(const Region& r);
// The same, with r's hull already at hand.
std::optional<Point> median_point(const Region& r, const Box& hull);
// The median of a union of boxes with hull `hull`, into m (its storage reused: no allocation once
// m has the domain's size); false when there are no boxes.
bool median_point(const Domain& d, std::span<const Box> boxes, const Box& hull, Point& m);

}  // namespace intervote
