#include "intervote/cgal/scenario.hpp"

#include "intervote/cgal/polygon_restriction.hpp"
#include "intervote/error.hpp"
#include "intervote/io/json_input.hpp"

namespace intervote::cgal {

using json_in::element;
using json_in::member;
using nlohmann::json;

namespace {

PolygonRestriction::Ring read_ring(const json& j, const std::string& field) {
  json_in::expect_array(j, field);
  PolygonRestriction::Ring out;
  out.reserve(j.size());
  for (std::size_t k = 0; k < j.size(); ++k) {
    const std::string f = element(field, k);
    if (!j[k].is_array() || j[k].size() != 2) throw InputError(f, "expected a pair [x, y]");
    out.push_back(
        {json_in::number(j[k][0], element(f, 0)), json_in::number(j[k][1], element(f, 1))});
  }
  return out;
}

RestrictionPtr read_polygon(const std::shared_ptr<const Domain>& d, const json& spec, bool keep,
                            const std::string& field) {
  json_in::expect_object(spec, field, {"over", "points", "holes"});
  if (!spec.contains("over")) throw InputError(member(field, "over"), "is required");
  if (!spec.contains("points")) throw InputError(member(field, "points"), "is required");
  const json& over = spec["over"];
  const std::string of = member(field, "over");
  json_in::expect_array(over, of);
  if (over.size() != 2) throw InputError(of, "expected two component names");
  const std::array<std::string, 2> names{json_in::string(over[0], element(of, 0)),
                                         json_in::string(over[1], element(of, 1))};
  const PolygonRestriction::Ring outer = read_ring(spec["points"], member(field, "points"));
  std::vector<PolygonRestriction::Ring> holes;
  if (spec.contains("holes")) {
    const std::string hf = member(field, "holes");
    json_in::expect_array(spec["holes"], hf);
    for (std::size_t h = 0; h < spec["holes"].size(); ++h)
      holes.push_back(read_ring(spec["holes"][h], element(hf, h)));
  }
  return std::make_shared<PolygonRestriction>(
      d, names, outer, holes,
      keep ? PolygonRestriction::Mode::keep : PolygonRestriction::Mode::forbid, field);
}

}  // namespace

void register_kinds(Registry& registry) {
  registry.restrictions.add(
      {"polygon",
       "a simple polygon over two named components, with optional holes, exact (CGAL)",
       {{"over", "the two component names [x, y]"},
        {"points", "the vertices [[x, y], ...]"},
        {"holes", "optional: rings of vertices cut out of it"}},
       read_polygon});
}

}  // namespace intervote::cgal
