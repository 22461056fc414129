#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "intervote/interval.hpp"

namespace intervote::json_in {

// Small readers for scenario files. Each throws InputError naming `field` (a JSON path such as
// "behaviors[2].propose.heading") on a wrong type or value; none accepts NaN or infinity.

// `j` is an object whose keys are all in `allowed` (an unknown key is an error naming it).
void expect_object(const nlohmann::json& j, const std::string& field,
                   std::initializer_list<std::string_view> allowed);
void expect_array(const nlohmann::json& j, const std::string& field);
double number(const nlohmann::json& j, const std::string& field);
std::uint64_t unsigned_integer(const nlohmann::json& j, const std::string& field);
std::string string(const nlohmann::json& j, const std::string& field);
bool boolean(const nlohmann::json& j, const std::string& field);
// A number v (the degenerate [v, v]) or a pair [lo, hi].
Interval bounds(const nlohmann::json& j, const std::string& field);
// field + "." + key, and field + "[" + i + "]".
std::string member(const std::string& field, std::string_view key);
std::string element(const std::string& field, std::size_t i);
// Parses text; a syntax error is an InputError on `field` with the byte position.
nlohmann::json parse(std::string_view text, const std::string& field);

}  // namespace intervote::json_in
