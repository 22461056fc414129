#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "intervote/geometry/domain.hpp"
#include "intervote/pipeline/alternative.hpp"

namespace intervote {

// Interval distances of the paper's §3.3, each normalised to [0, 1] (docs/design.md §3.4).
enum class Measure { hausdorff, dissemblance, median };
// How per-component values combine over the components a behaviour is not indifferent to.
enum class Combine { sum, max, euclidean };
// Denominator of dissemblance: the component's width (one for every alternative: the default)
// or 2 |hull(V ∪ W)| as in the paper's example.
enum class Scale { domain, pair };

struct PreferenceOptions {
  Measure measure = Measure::hausdorff;
  Combine combine = Combine::sum;
  Scale scale = Scale::domain;
};

// The measure between a behaviour's interval v and an alternative's w on one component.
double component_measure(const Component& c, Measure m, Scale s, const Interval& v,
                         const Interval& w);
// A behaviour's measure of an alternative's hull: combined over the components on which its
// proposal is not indifferent; with several proposals, the smallest; with none, 0.
double preference_measure(const Domain& d, const PreferenceOptions& o,
                          const std::vector<Alternative>& proposals, const Box& hull);
// Two measures tie when |a - b| <= 1e-9 * max(1, |a|, |b|). Inline: every ranking calls it.
inline bool tie(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

Measure parse_measure(std::string_view s, const std::string& field);
Combine parse_combine(std::string_view s, const std::string& field);
Scale parse_scale(std::string_view s, const std::string& field);
std::string_view to_string(Measure m);
std::string_view to_string(Combine c);
std::string_view to_string(Scale s);

}  // namespace intervote
