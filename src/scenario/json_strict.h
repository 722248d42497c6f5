// Strict JSON parsing: syntax errors give line and column; duplicate keys are errors (the
// standard parser would silently keep the last one).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace fb {

// Parses text; throws InputError "<source>:<line>:<col>: ..." or "<source>: <ptr>: duplicate key".
nlohmann::json ParseStrictJson(const std::string& text, const std::string& source);

// Reads and parses a file; a missing or unreadable file is an InputError naming it.
nlohmann::json LoadStrictJsonFile(const std::string& path);

// RFC 6901 escaping of one reference token ("~" -> "~0", "/" -> "~1").
std::string PointerToken(const std::string& key);

}  // namespace fb
