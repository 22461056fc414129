#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "intervote/error.hpp"
#include "intervote/geometry/domain.hpp"
#include "intervote/geometry/interval.hpp"

namespace intervote::json_in {

// Small readers for scenario files. Each throws InputError naming `field` (a JSON path such as
// "behaviors[2].propose.heading") on a wrong type or value; none accepts NaN or infinity.

// `j` is an object whose keys are all in `allowed` (an unknown key is an error naming it).
void expect_object(const nlohmann::json& j, const std::string& field,
                   std::initializer_list<std::string_view> allowed);
void expect_object(const nlohmann::json& j, const std::string& field,
                   const std::vector<std::string_view>& allowed);
void expect_array(const nlohmann::json& j, const std::string& field);
double number(const nlohmann::json& j, const std::string& field);
std::uint64_t unsigned_integer(const nlohmann::json& j, const std::string& field);
std::string string(const nlohmann::json& j, const std::string& field);
bool boolean(const nlohmann::json& j, const std::string& field);
// A number v (the degenerate [v, v]) or a pair [lo, hi].
Interval bounds(const nlohmann::json& j, const std::string& field);
// {"speed": 1, "heading": [20, 40], "other": "any"}: bounds by component name (an unknown
// component is an error naming it); with allow_any, components given as "any" are left out.
std::vector<std::pair<std::string, Interval>> named_bounds(const Domain& d, const nlohmann::json& j,
                                                           const std::string& field,
                                                           bool allow_any);
// The field-path helpers of error.hpp, where the readers use them.
using intervote::element;
using intervote::member;
// Deepest nesting of objects and arrays parse() accepts (a scenario needs about 10).
inline constexpr std::size_t kMaxDepth = 64;
// Most values (numbers, strings, objects, arrays, ...) parse() accepts: at most about 100 bytes
// each once parsed, so under 1 GiB; a million box restrictions take 6 million.
inline constexpr std::size_t kMaxValues = std::size_t{1} << 23;
// Parses text; a syntax error is an InputError on `field` with the byte position, a key that
// appears twice in one object an InputError naming its path (JSON leaves duplicates undefined;
// nlohmann would keep the last silently), nesting past kMaxDepth or more than kMaxValues values
// a LimitError naming where.
nlohmann::json parse(std::string_view text, const std::string& field);

}  // namespace intervote::json_in
