// A polytope region in plain numbers (RegionShape): each convex part as its box and facets,
// the doubles the region holds.

#include "intervote/linear/polytope_region.hpp"

namespace intervote::linear {

RegionShape PolytopeRegion::shape() const {
  RegionShape s;
  s.kind = std::string(kind());
  for (const Polytope& p : parts_) {
    RegionShape::Part part{p.box, {}};
    for (Eigen::Index f = 0; f < p.a.rows(); ++f) {
      RegionShape::HalfSpace h{p.over, {}, p.b[f]};
      for (Eigen::Index k = 0; k < p.a.cols(); ++k)
        h.a.push_back(p.a(f, k));
      part.facets.push_back(std::move(h));
    }
    s.parts.push_back(std::move(part));
  }
  return s;
}

}  // namespace intervote::linear
