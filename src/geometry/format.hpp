#pragma once

#include <charconv>
#include <string>

namespace intervote {

// The shortest text that reads back as v (for messages).
inline std::string format_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace intervote
