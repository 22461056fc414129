// AvoidObstacle's polygon restriction: the moves that end in the obstacle's cell, enclosed in a
// polygon (cell_polygon.hpp) and forbidden exactly by intervote::cgal.
#include "intervote/error.hpp"
#include "intervote/sim/behaviors.hpp"

#ifdef INTERVOTE_SIM_HAVE_CGAL
#include "intervote/cgal/polygon_restriction.hpp"
#include "intervote/sim/cell_polygon.hpp"
#endif

namespace intervote::sim {

#ifdef INTERVOTE_SIM_HAVE_CGAL

bool polygon_restriction_available() {
  return true;
}

RestrictionPtr avoid_polygon_restriction(const std::shared_ptr<const Domain>& domain, Vec2 p,
                                         Cell c) {
  if (near_distance(p, c) > (*domain)[0].max) return nullptr;
  return std::make_shared<cgal::PolygonRestriction>(
      domain, std::array<std::string, 2>{(*domain)[0].name, (*domain)[1].name},
      cell_polygon(p, c).vertices, std::vector<cgal::PolygonRestriction::Ring>{},
      cgal::PolygonRestriction::Mode::forbid, "restriction");
}

#else

bool polygon_restriction_available() {
  return false;
}

RestrictionPtr avoid_polygon_restriction(const std::shared_ptr<const Domain>&, Vec2, Cell) {
  throw InputError("restriction",
                   "the polygon AvoidObstacle restriction needs intervote::cgal; this build has "
                   "none (configure with CGAL)");
}

#endif

}  // namespace intervote::sim
