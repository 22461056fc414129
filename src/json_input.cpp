#include "intervote/json_input.hpp"

#include <cmath>

#include "intervote/error.hpp"

namespace intervote::json_in {

namespace {
std::string type_name(const nlohmann::json& j) {
  return j.type_name();
}
}  // namespace

std::string member(const std::string& field, std::string_view key) {
  return field.empty() ? std::string(key) : field + "." + std::string(key);
}

std::string element(const std::string& field, std::size_t i) {
  return field + "[" + std::to_string(i) + "]";
}

void expect_object(const nlohmann::json& j, const std::string& field,
                   std::initializer_list<std::string_view> allowed) {
  if (!j.is_object())
    throw InputError(field.empty() ? "scenario" : field, "expected an object, got " + type_name(j));
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    for (std::string_view a : allowed)
      known = known || key == a;
    if (!known) {
      std::string list;
      for (std::string_view a : allowed)
        list += (list.empty() ? "" : ", ") + std::string(a);
      throw InputError(member(field, key), "unknown key (expected one of: " + list + ")");
    }
  }
}

void expect_array(const nlohmann::json& j, const std::string& field) {
  if (!j.is_array()) throw InputError(field, "expected an array, got " + type_name(j));
}

double number(const nlohmann::json& j, const std::string& field) {
  if (!j.is_number()) throw InputError(field, "expected a number, got " + type_name(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(field, "must be a finite number");
  return v;
}

std::uint64_t unsigned_integer(const nlohmann::json& j, const std::string& field) {
  if (j.is_number_unsigned()) return j.get<std::uint64_t>();
  if (j.is_number_integer() && j.get<std::int64_t>() >= 0)
    return static_cast<std::uint64_t>(j.get<std::int64_t>());
  throw InputError(
      field, "expected a non-negative integer, got " +
                 (j.is_number() ? std::string("a negative or fractional number") : type_name(j)));
}

std::string string(const nlohmann::json& j, const std::string& field) {
  if (!j.is_string()) throw InputError(field, "expected a string, got " + type_name(j));
  return j.get<std::string>();
}

bool boolean(const nlohmann::json& j, const std::string& field) {
  if (!j.is_boolean()) throw InputError(field, "expected true or false, got " + type_name(j));
  return j.get<bool>();
}

Interval bounds(const nlohmann::json& j, const std::string& field) {
  if (j.is_number()) {
    const double v = number(j, field);
    return {v, v};
  }
  if (!j.is_array() || j.size() != 2)
    throw InputError(field, "expected a number or a pair [lo, hi]");
  return {number(j[0], element(field, 0)), number(j[1], element(field, 1))};
}

nlohmann::json parse(std::string_view text, const std::string& field) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(field, std::string("malformed JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double
    throw InputError(field, std::string("unreadable JSON: ") + e.what());
  }
}

}  // namespace intervote::json_in
