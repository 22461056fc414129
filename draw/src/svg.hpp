#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace intervote::draw::detail {

// A coordinate or value in SVG text: up to 2 decimals for coordinates (a hundredth of a pixel),
// shortest round-trip for values (num(v, -1)).
inline std::string num(double v, int decimals = 2) {
  char buf[32];
  if (decimals < 0)
    std::snprintf(buf, sizeof buf, "%.17g", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v == 0 ? 0.0 : v);
  std::string s(buf);
  if (decimals > 0 && s.find('.') != std::string::npos) {  // 12.50 -> 12.5, 3.00 -> 3
    while (s.back() == '0')
      s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

// A value as a reader reads it on a figure: at most 4 significant digits.
inline std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v == 0 ? 0.0 : v);
  return buf;
}

// Text and attribute values with XML's five special characters escaped.
inline std::string escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s)
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:  // control characters are not XML
        out += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
    }
  return out;
}

}  // namespace intervote::draw::detail
