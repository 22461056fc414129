#pragma once

#include <initializer_list>
#include <span>
#include <string>

#include "intervote/detail/small_vector.hpp"

#include "intervote/geometry/domain.hpp"

namespace intervote {

// A closed interval on one component. On a linear component lo <= hi inside [min, max].
// On a circular component an arc, stored as the user writes it: lo in [min, max), hi in
// [min, max]; lo > hi passes through the seam ([350, 10] is 20 degrees wide), lo == hi is a
// point, [min, max] is the whole circle. Results of the interval operations below are written
// with hi = max rather than min ([300, 360], not [300, 0]). Bounds are never computed, only
// selected, so the algebra is exact: [350.3, 10.7] minus anything prints 350.3 and 10.7.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;

  bool degenerate() const { return hi == lo; }
  friend bool operator==(const Interval&, const Interval&) = default;
};

// Length of the interval (along the arc on a circle).
double width(const Component& c, const Interval& v);
// The whole component: [min, max], or the whole circle.
Interval whole(const Component& c);
// Wraps x into [min, min + P) on a circular component; identity on a linear one.
double wrap(const Component& c, double x);
// Builds the interval the user means by [a, b]: checks finiteness and, on a linear component,
// a <= b; on a circular one, a > b is an arc through the seam and b - a >= P the whole circle.
// With `within_domain` (proposals, current values) bounds outside [min, max] are an InputError
// on `field`; without it (restrictions) they may reach past the domain: a linear interval is
// kept as given, an arc is wrapped onto the circle.
Interval make_interval(const Component& c, double a, double b, bool within_domain,
                       const std::string& field);
// Geodesic distance on the component (plain |a - b| on a linear one).
double distance(const Component& c, double a, double b);
// Membership of the closed interval (on the circle, modulo the period).
bool contains(const Component& c, const Interval& v, double x);
// Midpoint (along the arc on a circle, wrapped into [min, min + P)).
double midpoint(const Component& c, const Interval& v);
// The point of v nearest to x (geodesically on a circle).
double nearest(const Component& c, const Interval& v, double x);
// Whether two closed intervals share a point (modulo the period on a circle).
bool intersects(const Component& c, const Interval& a, const Interval& b);

// The few intervals one interval operation yields (at most 2; room for 3).
using IntervalList = boost::container::static_vector<Interval, 3>;

// cl(a \ v) and a ∩ v on one component (the paper's Table 1, and its circular version).
// `outside` gets the closure of a \ v (0, 1 or 2 intervals), `inside` gets a ∩ v (0, 1 or 2
// on a circle). A degenerate v strictly inside a non-degenerate a removes nothing (closure).
void difference(const Component& c, const Interval& a, const Interval& v, IntervalList& outside,
                IntervalList& inside);
// a ∩ v, appended to `out` (up to 2 intervals on a circle).
void intersection(const Component& c, const Interval& a, const Interval& v, IntervalList& out);
// The smallest interval containing all of `parts` (on a circle: the complement of the largest
// gap between them; a tie between gaps goes to the gap that starts first).
Interval hull(const Component& c, std::span<const Interval> parts);
inline Interval hull(const Component& c, std::initializer_list<Interval> parts) {
  return hull(c, std::span<const Interval>(parts.begin(), parts.size()));
}

}  // namespace intervote
