// Text for messages: numbers in their shortest form ("0.444", "1e+07", "inf"), and user text
// made safe for a one-line message (escaped, bounded).
#pragma once

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>

namespace fb {

inline std::string NumberText(double v, int precision = 6) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

// Four significant digits: a value quoted in a message about a range or a limit.
inline std::string ShortNumber(double v) { return NumberText(v, 4); }

// True when s is well-formed UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF).
bool IsValidUtf8(std::string_view s);

// s as it may appear inside a one-line message: control characters (C0, DEL, C1, U+2028/9) as
// \n, \t, \r or \u00XX, bytes that are not valid UTF-8 as \xNN, and, when the result is longer
// than max_bytes, its middle replaced by "...". Never contains a newline.
std::string OneLine(std::string_view s, std::size_t max_bytes = 2000);

// OneLine of s in double quotes, for echoing a user's value or key ("\"ab\\ncd\"").
std::string Quoted(std::string_view s, std::size_t max_bytes = 60);

}  // namespace fb
