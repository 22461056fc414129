#include "intervote/io/json_input.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "intervote/error.hpp"

namespace intervote::json_in {

namespace {
std::string type_name(const nlohmann::json& j) {
  return j.type_name();
}
}  // namespace

void expect_object(const nlohmann::json& j, const std::string& field,
                   std::initializer_list<std::string_view> allowed) {
  expect_object(j, field, std::vector<std::string_view>(allowed));
}

void expect_object(const nlohmann::json& j, const std::string& field,
                   const std::vector<std::string_view>& allowed) {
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

namespace {
// What was given instead of bounds, for the message: `the string "1"`, `an array of 3`, ...
std::string given(const nlohmann::json& j) {
  if (j.is_string())
    return "the string " + j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (j.is_array()) return "an array of " + std::to_string(j.size());
  return type_name(j);
}
}  // namespace

Interval bounds(const nlohmann::json& j, const std::string& field) {
  if (j.is_number()) {
    const double v = number(j, field);
    return {v, v};
  }
  if (!j.is_array() || j.size() != 2)
    throw InputError(field, "expected a number or an interval [lo, hi], got " + given(j));
  return {number(j[0], element(field, 0)), number(j[1], element(field, 1))};
}

std::vector<std::pair<std::string, Interval>> named_bounds(const Domain& d, const nlohmann::json& j,
                                                           const std::string& field,
                                                           bool allow_any) {
  if (!j.is_object()) throw InputError(field, "expected an object of component bounds");
  std::vector<std::pair<std::string, Interval>> out;
  for (const auto& [key, value] : j.items()) {
    const std::string f = member(field, key);
    d.index(key, f);  // unknown component: an error naming it
    if (allow_any && value.is_string() && value.get<std::string>() == "any") continue;
    if (allow_any && !value.is_number() && !(value.is_array() && value.size() == 2))
      throw InputError(f,
                       "expected a number, an interval [lo, hi] or \"any\", got " + given(value));
    out.emplace_back(key, bounds(value, f));
  }
  return out;
}

namespace {
// Where the parser is: one frame per open object or array, to name a duplicate key's path.
struct Frame {
  bool object = false;
  std::set<std::string, std::less<>> keys = {};
  std::string key = {};
  std::size_t index = 0;
};

// A first pass over the text that builds nothing: it refuses nesting past kMaxDepth, more than
// kMaxValues values (so the document built next has a bounded size: parsing that ran out of
// memory half-way would abort in nlohmann's destructor) and keys that appear twice in one
// object, naming where. (nlohmann's parser callback would do the same
// in one pass, but it rescans the enclosing array at every object's end: quadratic.)
class Checker final : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit Checker(const std::string& root) : root_(root) {}

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(true); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Frame& top = frames_.back();
    top.key = k;
    if (!top.keys.insert(k).second) throw InputError(path(), "duplicate key");
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;  // the second pass reports it, with the parser's message
  }

 private:
  std::string path() const {
    std::string out;
    for (const Frame& f : frames_)
      out = f.object ? member(out, f.key) : element(out, f.index);
    return out.empty() ? root_ : out;
  }
  bool open(bool object) {
    if (frames_.size() >= kMaxDepth)
      throw LimitError(path() + ": JSON nested deeper than the limit of " +
                       std::to_string(kMaxDepth) + " levels");
    frames_.push_back({object});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return value();
  }
  // A value of the enclosing array is complete: the next one has the next index.
  bool value() {
    if (++values_ > kMaxValues)
      throw LimitError(path() + ": more JSON values than the limit of " +
                       std::to_string(kMaxValues));
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
    return true;
  }

  std::string root_;
  std::vector<Frame> frames_;
  std::size_t values_ = 0;
};
}  // namespace

namespace {
// "at line L, column C" of the 1-based byte offset `byte` (where the parser stopped); "at column
// C" in a text of one line (a line of `decide --jsonl`, whose line number is the stream's).
std::string position(std::string_view text, std::size_t byte) {
  const std::size_t before = std::min(byte > 0 ? byte - 1 : 0, text.size());
  std::size_t line = 1, start = 0;
  for (std::size_t i = 0; i < before; ++i)
    if (text[i] == '\n') ++line, start = i + 1;
  const std::string column = "column " + std::to_string(before - start + 1);
  if (text.find('\n') == std::string_view::npos) return "at " + column;
  return "at line " + std::to_string(line) + ", " + column;
}

// The parser's message without its internals: "[json.exception.parse_error.101] parse error at
// line 1, column 13: syntax error while parsing value - unexpected end of input; expected '['"
// becomes "unexpected end of input; expected '['". The "last read" token goes too: the position
// says where, and the token may hold the bytes that were not text.
std::string reason(const nlohmann::json::exception& e) {
  std::string what = e.what();
  if (what.starts_with("[json.exception.")) what.erase(0, what.find("] ") + 2);
  if (what.starts_with("parse error")) what.erase(0, what.find(": ") + 2);
  if (what.starts_with("syntax error while parsing ")) what.erase(0, what.find(" - ") + 3);
  std::string out;
  for (std::size_t at = 0; at <= what.size();) {
    std::size_t end = what.find("; ", at);
    if (end == std::string::npos) end = what.size();
    const std::string part = what.substr(at, end - at);
    if (!part.starts_with("last read:")) out += (out.empty() ? "" : "; ") + part;
    at = end + 2;
  }
  return out;
}
}  // namespace

nlohmann::json parse(std::string_view text, const std::string& field) {
  Checker checker(field);
  try {
    nlohmann::json::sax_parse(text.begin(), text.end(), &checker);  // syntax errors: below
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(field, "malformed JSON " + position(text, e.byte) + ": " + reason(e));
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double
    throw InputError(field, "unreadable JSON: " + reason(e));
  }
}

}  // namespace intervote::json_in
