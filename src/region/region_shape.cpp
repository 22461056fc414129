// The plain-number shapes of the core's region kinds (region_shape.hpp).
#include "intervote/region/box_region.hpp"
#include "intervote/region/paved_region.hpp"

namespace intervote {

RegionShape Region::shape() const {
  RegionShape s;
  s.kind = std::string(kind());
  s.exact = false;
  for (const RegionPtr& c : cells())
    s.cells.push_back({c->hull(), false});
  return s;
}

RegionShape BoxRegion::shape() const {
  RegionShape s;
  s.kind = std::string(kind());
  for (const Box& b : boxes_)
    s.cells.push_back({b, true});
  return s;
}

RegionShape PavedRegion::shape() const {
  RegionShape s;
  s.kind = std::string(kind());
  for (const Cell& c : cells_)
    s.cells.push_back({c.box, c.proved});
  return s;
}

}  // namespace intervote
