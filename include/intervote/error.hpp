#pragma once

#include <stdexcept>
#include <string>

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

// A documented limit was reached (e.g. the agenda cap). The CLI exits with status 3.
class LimitError : public Error {
 public:
  using Error::Error;
};

}  // namespace intervote
