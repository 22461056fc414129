#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace intervote {

// One parameter's value: a flag, a whole number, a number, a text or a list of texts.
using ParameterValue =
    std::variant<bool, std::int64_t, double, std::string, std::vector<std::string>>;

struct Parameter {
  std::string name;
  ParameterValue value;
  bool operator==(const Parameter&) const = default;
};

// An object's parameters as name = value, in the order the object declares them (OMPL's
// parameters, declared by the planner itself): how a voting rule, point selector or arbiter
// describes itself (`parameters()`), and what a registry builds one from. No JSON: the readers
// turn their files into these.
class Parameters {
 public:
  Parameters() = default;
  Parameters(std::initializer_list<Parameter> list);

  // Sets `name` to `value`: replaces its value, or appends it.
  void set(std::string_view name, ParameterValue value);
  // nullptr when `name` is not set.
  const ParameterValue* find(std::string_view name) const;
  bool contains(std::string_view name) const { return find(name) != nullptr; }

  // The value of `name` as a type. Throws InputError on `name` when it is absent or of another
  // type; a whole number reads as a number, and a number without a fraction as a whole number.
  bool flag(std::string_view name) const;
  std::int64_t integer(std::string_view name) const;
  double number(std::string_view name) const;
  const std::string& text(std::string_view name) const;
  const std::vector<std::string>& texts(std::string_view name) const;

  std::size_t size() const { return list_.size(); }
  bool empty() const { return list_.empty(); }
  std::vector<Parameter>::const_iterator begin() const { return list_.begin(); }
  std::vector<Parameter>::const_iterator end() const { return list_.end(); }
  bool operator==(const Parameters&) const = default;

 private:
  std::vector<Parameter> list_;
};

// The value as text, for messages and --help: true, 1000, 0.1, average, [Avoid, TowardGoal].
std::string to_string(const ParameterValue& v);
// What a value is, for messages: "a flag", "a whole number", "a number", "a text", "a list of
// texts".
std::string_view type_name(const ParameterValue& v);

}  // namespace intervote
