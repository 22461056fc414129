#pragma once

#include <array>
#include <optional>
#include <string>

#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/decision.hpp"

namespace intervote::draw {

struct SvgOptions {
  // The two components drawn, by name (u, v). Unset: the domain's two components; required
  // when the domain has more.
  std::optional<std::array<std::string, 2>> plane;
  // Side of the plot area in pixels (the legend and the caption come beside and below).
  double size = 360;
  // A title above the picture (empty: none).
  std::string title;
};

// A picture of one decision as SVG text (docs/visualisation.md): the action space in the plane
// of two components (polar for a circular and a linear one, Cartesian otherwise), each
// behaviour's proposals (dashed outlines) and restrictions (the part of the plane they forbid,
// hatched per kind), the agenda's pieces filled by score, the winner outlined, the action and
// the current action marked, a legend, and a caption summarising the other components. The
// scenario is the one the decision was made on. Throws InputError on field "plane" when the
// plane names an unknown component, the same one twice, or is missing over more than two
// components, or the domain has fewer than two.
std::string decision_svg(const Scenario& s, const Decision& d, const SvgOptions& options = {});

}  // namespace intervote::draw
