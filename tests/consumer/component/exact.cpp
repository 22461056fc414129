// The exact types of the polygon solver, asked for: exact.hpp, linked with intervote::cgal_exact.
#include <intervote/cgal/exact.hpp>

#include <cstdio>

int main() {
  using namespace intervote;
  const auto domain = std::make_shared<const Domain>(
      std::vector<Component>{{"speed", 0, 3, false}, {"heading", 0, 360, true}});
  const cgal::PolygonRestriction triangle(domain, {"speed", "heading"}, {{0, 0}, {2, 0}, {2, 90}},
                                          {}, cgal::PolygonRestriction::Mode::forbid);
  if (triangle.set().area() != cgal::FT(90)) {
    std::fprintf(stderr, "the triangle's exact area is not 90\n");
    return 1;
  }
  return 0;
}
