#include "intervote/parameters.hpp"

#include <charconv>
#include <cmath>

#include "intervote/error.hpp"

namespace intervote {

Parameters::Parameters(std::initializer_list<Parameter> list) {
  for (const Parameter& p : list)
    set(p.name, p.value);
}

void Parameters::set(std::string_view name, ParameterValue value) {
  for (Parameter& p : list_)
    if (p.name == name) {
      p.value = std::move(value);
      return;
    }
  list_.push_back({std::string(name), std::move(value)});
}

const ParameterValue* Parameters::find(std::string_view name) const {
  for (const Parameter& p : list_)
    if (p.name == name) return &p.value;
  return nullptr;
}

namespace {

const ParameterValue& need(const Parameters& ps, std::string_view name) {
  const ParameterValue* v = ps.find(name);
  if (v == nullptr) throw InputError(std::string(name), "is required");
  return *v;
}

[[noreturn]] void wrong_type(std::string_view name, std::string_view expected,
                             const ParameterValue& v) {
  throw InputError(std::string(name),
                   "expected " + std::string(expected) + ", got " + std::string(type_name(v)));
}

}  // namespace

bool Parameters::flag(std::string_view name) const {
  const ParameterValue& v = need(*this, name);
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  wrong_type(name, "a flag", v);
}

std::int64_t Parameters::integer(std::string_view name) const {
  const ParameterValue& v = need(*this, name);
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return *i;
  // 2^63 as a double: the first one past the int64 range.
  if (const double* d = std::get_if<double>(&v);
      d != nullptr && std::trunc(*d) == *d && std::fabs(*d) < 9223372036854775808.0)
    return static_cast<std::int64_t>(*d);
  wrong_type(name, "a whole number", v);
}

double Parameters::number(std::string_view name) const {
  const ParameterValue& v = need(*this, name);
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  wrong_type(name, "a number", v);
}

const std::string& Parameters::text(std::string_view name) const {
  const ParameterValue& v = need(*this, name);
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  wrong_type(name, "a text", v);
}

const std::vector<std::string>& Parameters::texts(std::string_view name) const {
  const ParameterValue& v = need(*this, name);
  if (const auto* l = std::get_if<std::vector<std::string>>(&v)) return *l;
  wrong_type(name, "a list of texts", v);
}

std::string to_string(const ParameterValue& v) {
  struct Print {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const {
      char buf[32];  // the shortest text that reads back as d (0.1, not 0.10000000000000001)
      const auto r = std::to_chars(buf, buf + sizeof buf, d);
      return std::string(buf, r.ptr);
    }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<std::string>& l) const {
      std::string out = "[";
      for (std::size_t k = 0; k < l.size(); ++k)
        out += (k == 0 ? "" : ", ") + l[k];
      return out + "]";
    }
  };
  return std::visit(Print{}, v);
}

std::string_view type_name(const ParameterValue& v) {
  switch (v.index()) {
    case 0:
      return "a flag";
    case 1:
      return "a whole number";
    case 2:
      return "a number";
    case 3:
      return "a text";
    default:
      return "a list of texts";
  }
}

}  // namespace intervote
