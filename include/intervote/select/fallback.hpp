#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "intervote/pipeline/behavior.hpp"

namespace intervote {

// The empty-agenda fallback, in the spirit of RVO2's third linear program: when every
// alternative was removed, the point of the domain that keeps every hard restriction and
// minimises the worst weighted violation max_k w_k * violation_k(x) of the soft ones
// (Behavior::soft; Restriction::violation, a normalized distance). Off in the paper's presets
// (Options::fallback).
//
// How: the hard restrictions are applied to the whole domain (exactly, as any alternative);
// each cell of that region is searched on a grid (at most 9 points per component, fewer when
// there are many cells: about 20000 points in all), then a compass search refines the best point
// inside the region. Among equal costs the point nearest the current action wins (then the first
// found). Deterministic. nullopt when the hard restrictions leave nothing.
std::optional<Point> fallback_point(const std::shared_ptr<const Domain>& domain,
                                    const std::vector<Behavior>& behaviors,
                                    const std::optional<Point>& current);

}  // namespace intervote
