#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace intervote {

// Every error the library raises derives from Error; nothing in the library aborts.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Invalid input: the message starts with the offending field, e.g.
// "behaviors[2].propose.heading: lo > hi on a linear component". The CLI exits with status 2.
class InputError : public Error {
 public:
  InputError(const std::string& field, const std::string& what)
      : Error(field.empty() ? what : field + ": " + what), field_(field) {}
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

// Field paths for error messages: field + "." + key (key alone when field is empty), and
// field + "[" + i + "]", e.g. member(element("behaviors", 2), "propose") is "behaviors[2].propose".
inline std::string member(const std::string& field, std::string_view key) {
  return field.empty() ? std::string(key) : field + "." + std::string(key);
}
inline std::string element(const std::string& field, std::size_t i) {
  return field + "[" + std::to_string(i) + "]";
}

// A documented limit was reached (e.g. the agenda cap). The CLI exits with status 3.
class LimitError : public Error {
 public:
  using Error::Error;
};

}  // namespace intervote
