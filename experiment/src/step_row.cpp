#include "intervote/experiment/step_row.hpp"

#include <string>

#include "intervote/error.hpp"

namespace intervote::experiment {

std::string_view to_string(LockCause cause) {
  switch (cause) {
    case LockCause::no_action:
      return "no-action";
    case LockCause::blocked:
      return "blocked";
    case LockCause::none:
      break;
  }
  return "";
}

LockCause parse_lock_cause(std::string_view text) {
  if (text.empty()) return LockCause::none;
  if (text == "no-action") return LockCause::no_action;
  if (text == "blocked") return LockCause::blocked;
  throw InputError("lock", "unknown lock cause \"" + std::string(text) + "\"");
}

}  // namespace intervote::experiment
