// decide --jsonl: a stream of scenarios, one decision or one error per line.
#include <algorithm>
#include <ios>
#include <new>
#include <string>

#include "decide.hpp"
#include "input.hpp"
#include "intervote/error.hpp"

namespace intervote::cli {

namespace {

constexpr std::size_t kMaxLine = std::size_t{kMaxInputMiB} << 20;

enum class Line { text, too_long, end };

// The next line of `in` into `line`, without its '\n'. A line past kMaxLine bytes is read to
// its end but not kept, so one huge line costs no memory and the stream goes on after it.
Line next_line(std::streambuf& in, std::string& line) {
  line.clear();
  bool any = false, over = false;
  for (int c = in.sbumpc(); c != std::char_traits<char>::eof(); c = in.sbumpc()) {
    any = true;
    if (c == '\n') break;
    if (line.size() < kMaxLine)
      line.push_back(static_cast<char>(c));
    else
      over = true;
  }
  if (!any) return Line::end;
  return over ? Line::too_long : Line::text;
}

bool blank(const std::string& line) {
  return std::all_of(line.begin(), line.end(),
                     [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
}

// One failed line: {"error": {"line": n, "status": s, "field": f, "message": m}}, `field` left
// out when the error names none. The message may quote bytes of a line that are not UTF-8.
std::string error_line(std::size_t line, int status, const std::string& field,
                       const std::string& message) {
  nlohmann::ordered_json e = {{"line", line}, {"status", status}};
  if (!field.empty()) e["field"] = field;
  e["message"] = message;
  return nlohmann::ordered_json{{"error", std::move(e)}}.dump(
      -1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

// How grave a failure's status is: internal errors, then limits, then invalid input.
int gravity(int status) {
  return status == 1 ? 3 : status == 3 ? 2 : status == 2 ? 1 : 0;
}

}  // namespace

int decide_lines(std::istream& in, std::ostream& out, const ScenarioReader& reader,
                 const std::string& name, const DecideExtras& extras) {
  Workspace workspace;  // one for the stream: its buffers grow to the largest scenario
  int status = 0;
  std::string text;
  for (std::size_t n = 1;; ++n) {
    Line kind = Line::end;
    try {
      kind = next_line(*in.rdbuf(), text);
    } catch (const std::ios_base::failure&) {  // e.g. FILE is a directory
      throw InputError(name, "cannot read");
    }
    if (kind == Line::end) break;
    if (kind == Line::text && blank(text)) continue;
    std::string result;
    int failed = 0;
    try {
      if (kind == Line::too_long)
        throw LimitError("line longer than the limit of " + std::to_string(kMaxInputMiB) + " MiB");
      result = decide_scenario(reader.parse(text), workspace, 0, extras).dump();
    } catch (const InputError& e) {
      failed = 2;
      const std::string what = e.what();
      result =
          error_line(n, 2, e.field(), e.field().empty() ? what : what.substr(e.field().size() + 2));
    } catch (const LimitError& e) {
      failed = 3;
      result = error_line(n, 3, "", e.what());
    } catch (const std::bad_alloc&) {
      failed = 3;
      result = error_line(n, 3, "", "out of memory");
    } catch (const std::exception& e) {
      failed = 1;
      result = error_line(n, 1, "", std::string("internal error: ") + e.what());
    }
    if (failed != 0) {
      workspace = Workspace();  // nothing of a decision that threw half-way is kept
      if (gravity(failed) > gravity(status)) status = failed;
    }
    out << result << '\n' << std::flush;  // a program driving the stream waits for each line
  }
  return status;
}

}  // namespace intervote::cli
