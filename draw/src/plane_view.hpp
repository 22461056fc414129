#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "intervote/geometry/box.hpp"
#include "intervote/geometry/domain.hpp"

namespace intervote::draw::detail {

// A point of the drawn plane in the domain's values: u of the first drawn component, v of the
// second.
using UV = std::array<double, 2>;
using UVRing = std::vector<UV>;

// How the plane of two components maps onto the picture. Polar when one component is circular
// and the other linear (the paper's picture of a move: the heading clockwise from up, the speed
// outward from the centre, as the grid world's moves go: +y is heading 0); Cartesian
// otherwise (u rightward, v upward).
class PlaneView {
 public:
  // Components u and v of d (u != v); the picture's plot area: centre (cx, cy) and radius r
  // (polar), or the square of side 2r around the centre (Cartesian).
  PlaneView(const Domain& d, std::size_t u, std::size_t v, double cx, double cy, double r);

  bool polar() const { return polar_; }
  std::size_t u() const { return u_; }
  std::size_t v() const { return v_; }
  const Component& cu() const { return cu_; }
  const Component& cv() const { return cv_; }

  // The picture's coordinates of a plane point.
  std::array<double, 2> at(const UV& p) const;
  // An SVG path ("M ... Z") of closed rings in plane values; edges are followed in the plane's
  // values (a straight edge of constant speed is an arc in polar).
  std::string path(const std::vector<UVRing>& rings) const;
  // The picture of a box's intervals on the two components as rings: an arc through the seam
  // is one ring in polar (angles run on), two in Cartesian (cut at the seam).
  std::vector<UVRing> rings(const Box& b) const;
  // The whole plane (the disc or the square) as a path.
  std::string outline() const;
  // Grid lines, ticks and axis labels.
  std::string axes() const;
  // data-* attributes that state the mapping, so a reader can place values independently.
  std::string mapping_attributes() const;

 private:
  std::size_t u_, v_;
  Component cu_, cv_;
  bool polar_;
  bool angle_is_u_ = false;  // polar: which component is the angle
  double cx_, cy_, r_;
};

}  // namespace intervote::draw::detail
