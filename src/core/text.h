// Text for messages: numbers in their shortest form ("0.444", "1e+07", "inf"), and user text
// made safe for a one-line message (escaped, bounded).
#pragma once

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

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

// The candidate closest to word by edit distance (insertions, deletions, substitutions and
// swaps of two neighbours, ignoring case), when it is close enough to be a likely typo: at most
// a third of the longer name's characters differ (at least one). "" when none is.
std::string ClosestName(const std::string& word, const std::vector<std::string>& candidates);
// " (did you mean NAME?)" for ClosestName, or "" when there is none.
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

// "a, b, c": the names joined by ", "; past max_names, the rest counted ("a, b and 40 more").
std::string NameList(const std::vector<std::string>& names, std::size_t max_names = 1000);

}  // namespace fb
