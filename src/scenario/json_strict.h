// Strict JSON parsing: syntax errors give line and column; duplicate keys are errors (the
// standard parser would silently keep the last one); so are numbers beyond the range of a
// double and nesting deeper than kMaxJsonDepth, which no scenario needs and which would make
// later recursive code (copies, messages) overflow the stack.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace fb {

// Arrays and objects inside each other, at most (a scenario needs four).
inline constexpr int kMaxJsonDepth = 64;
// Largest scenario file read (a scenario is a few kB).
inline constexpr long kMaxJsonFileBytes = 16L << 20;

// Parses text; throws InputError "<source>:<line>:<col>: invalid JSON: ..." or
// "<source>: <ptr>: duplicate key ..." (or a number out of range, or nesting too deep).
nlohmann::json ParseStrictJson(const std::string& text, const std::string& source);

// Like ParseStrictJson, but text that is not JSON syntax at all returns false (*out untouched);
// JSON that breaks the strict rules still throws InputError.
// Pointers in its messages start with at, the place of the value in a larger document.
bool TryParseStrictJson(const std::string& text, const std::string& source, nlohmann::json* out,
                        const std::string& at = "");

// Reads and parses a file; a missing, unreadable or oversized file, or a folder, is an
// InputError naming it.
nlohmann::json LoadStrictJsonFile(const std::string& path);

// RFC 6901 escaping of one reference token ("~" -> "~0", "/" -> "~1").
std::string PointerToken(const std::string& key);

// What a value is, for a message: bounded, one line, never recursive (a value may be nested
// deep or hold any text), e.g. "the string \"abc\"", "an empty object", "null", "3.5".
std::string DescribeJson(const nlohmann::json& j);

}  // namespace fb
