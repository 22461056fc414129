#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"

namespace intervote::cli {

// Most repetitions `decide --repeat` takes: a million decisions of a paper-sized scenario take
// tens of seconds; more is a typo, refused rather than clamped.
inline constexpr std::size_t kMaxRepeat = 1'000'000;

// The --repeat value: a whole number in [1, kMaxRepeat], else an InputError naming "repeat".
std::size_t parse_repeat(const std::string& text);

// The first field where two decisions differ ("scores[2]", "agenda[0].hull[1]"), doubles
// compared bit for bit, or nullopt when they are the same.
std::optional<std::string> first_difference(const Decision& a, const Decision& b);

// Decides the scenario `times` more times on `workspace` (the one `reference` was made on, so
// they are steady-state decisions), timing each call alone in thread CPU time, and checks each
// decision equals `reference`: an Error names the first repetition that differs. Returns the
// "timing" object: decisions, cpu_us_mean, cpu_us_min, cpu_us_median.
nlohmann::ordered_json time_decisions(const ActionSelector& selector, const Scenario& s,
                                      const Decision& reference, std::size_t times,
                                      Workspace& workspace);

}  // namespace intervote::cli
