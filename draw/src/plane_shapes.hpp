#pragma once

#include <vector>

#include "intervote/region/region_shape.hpp"
#include "plane_view.hpp"

namespace intervote::draw::detail {

// A region's shape as the picture shows it: closed rings in the plane's values (holes as rings
// of their own, drawn with the even-odd rule), and whether what is drawn is only an outer
// projection (the region also depends on components off the plane, or the kind gave only
// hulls).
struct PlaneShape {
  std::vector<UVRing> rings;
  bool projected = false;
};

PlaneShape plane_shape(const PlaneView& view, const Domain& d, const RegionShape& shape);

}  // namespace intervote::draw::detail
