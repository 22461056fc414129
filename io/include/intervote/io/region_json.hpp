#pragma once

#include <nlohmann/json.hpp>

#include "intervote/io/scenario.hpp"
#include "intervote/region/region_shape.hpp"

namespace intervote {

// A region's shape as JSON (docs/scenario-format.md, "Regions: decide --regions"): {"kind",
// "exact", and the kind's own keys: "boxes", "cells" (each {"box", "inside"}), "parts" (each
// {"box", "halfspaces": [{"a": {component: coefficient}, "le": b}]}), or "over", "polygons"
// (each {"outer", "holes", "rest"}) and "segments" (each {"from", "to", "rest"})}.
nlohmann::ordered_json region_json(const Domain& d, const RegionShape& shape);

// `decide --regions`: adds each agenda entry's exact region, as "region", to a decision that
// to_json(s, d) printed.
void add_regions(const Scenario& s, const Decision& d, nlohmann::ordered_json& out);

}  // namespace intervote
