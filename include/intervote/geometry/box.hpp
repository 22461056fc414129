#pragma once

#include <functional>

#include <span>
#include <string>
#include <vector>

#include "intervote/detail/small_vector.hpp"

#include "intervote/geometry/domain.hpp"
#include "intervote/geometry/interval.hpp"

namespace intervote {

// A point of the action space, one value per component in domain order.
using Point = std::vector<double>;
// A closed box, one interval per component in domain order. Up to 4 components are stored
// inline, so the box algebra of the paper's 2-component actions does not touch the heap.
using Box = boost::container::small_vector<Interval, 4>;
// Boxes of one region: up to two (a box cut once by a forbidden corner) are stored inline.
using BoxList = boost::container::small_vector<Box, 2>;

// Checks a box built in C++: one interval per component, finite, lo <= hi, an arc stored as
// Interval says (lo in [min, min + P), width at most P); with `within_domain` also inside the
// domain. Throws InputError naming `field`.
void check_box(const Domain& d, const Box& b, bool within_domain, const std::string& field);
// The same test without an error: true when check_box would not throw.
bool valid_box(const Domain& d, const Box& b, bool within_domain);
// The whole domain as a box.
Box whole(const Domain& d);
bool contains(const Domain& d, const Box& b, const Point& x);
bool intersects(const Domain& d, const Box& a, const Box& b);
// Product of the widths: 0 for a box that is degenerate on some component.
double volume(const Domain& d, const Box& b);
// Number of components on which the box has positive width.
std::size_t dimension(const Box& b);
Point midpoint(const Domain& d, const Box& b);
// The point of b nearest to x (per component; geodesic on circles).
Point nearest(const Domain& d, const Box& b, const Point& x);
// Calls f on each point of a grid of n points per component over b (from lo to hi, along the
// arc on a circle; one point, the middle, when n is 1; one point on a degenerate component),
// the last component varying fastest.
void for_each_grid_point(const Domain& d, const Box& b, int n,
                         const std::function<void(const Point&)>& f);
// Euclidean distance with each component divided by its width (geodesic on circles).
double normalized_distance(const Domain& d, const Point& a, const Point& b);
// normalized_distance(d, nearest(d, b, x), x), without making the point.
double normalized_distance(const Domain& d, const Box& b, const Point& x);

// Whether forbidding r changes a: on every component r meets a, and not only in a point of a
// wider interval. When it does not, cl(a \ r) is a itself.
bool cuts(const Domain& d, const Box& a, const Box& r);
// Whether a lies inside k (keeping k changes nothing).
bool inside(const Domain& d, const Box& a, const Box& k);

// cl(a \ r), peeled in component order (docs/design.md §3.2): the parts of a outside r along
// component 1, then inside r's slab of component 1 the parts outside r along component 2, and so
// on. Appends at most 2n boxes (a few more on circles, where a slab may have two arcs) to `out`.
void subtract(const Domain& d, const Box& a, const Box& r, BoxList& out);
// a ∩ k, appended to `out` (several boxes only when an arc meets an arc twice).
void intersect(const Domain& d, const Box& a, const Box& k, BoxList& out);
// A union of boxes restricted by one box: cl(boxes \ r) and boxes ∩ k, into `out` (cleared
// first). False, with `out` untouched, when the restriction changes nothing: then the result is
// `boxes` itself. What BoxRegion::forbid and keep compute.
bool forbid_boxes(const Domain& d, std::span<const Box> boxes, const Box& r, BoxList& out);
bool keep_boxes(const Domain& d, std::span<const Box> boxes, const Box& k, BoxList& out);
// The boxes of a list as a span (boost's small_vector does not convert by itself).
inline std::span<const Box> as_span(const BoxList& boxes) {
  return {boxes.data(), boxes.size()};
}
// Whether some box of a list holds x.
bool contains(const Domain& d, std::span<const Box> boxes, const Point& x);
// The index of the box of a non-empty list nearest to x in normalized distance (the first of
// equals).
std::size_t nearest_box(const Domain& d, std::span<const Box> boxes, const Point& x);
// The interval hull of boxes (the smallest box containing them all).
Box hull(const Domain& d, std::span<const Box> boxes);
inline Box hull(const Domain& d, const BoxList& boxes) {
  return hull(d, as_span(boxes));
}

// Canonical order of boxes (docs/design.md §3.3): lower bounds lexicographically in component
// order, then upper bounds.
bool canonical_less(const Box& a, const Box& b);
// Sorts boxes into canonical order, moving none when they are in it already (the usual case).
void sort_canonical(BoxList& boxes);

}  // namespace intervote
