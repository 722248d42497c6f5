// Strict reading of the gate's JSON files (baselines, claims): every key known, every value
// where it is expected, and an error that names the file and the JSON pointer.
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace fb::gate {

// key as one token of a JSON pointer (RFC 6901: "~" → "~0", "/" → "~1").
std::string PointerToken(const std::string& key);

// Throws InputError at src, at/<key> for the first key of j that allowed lacks, listing them.
void OnlyKeys(const nlohmann::json& j, const std::set<std::string>& allowed, const std::string& src,
              const std::string& at);

// parent[key], which must be an object; otherwise an InputError at src, at/key.
const nlohmann::json& Object(const nlohmann::json& parent, const std::string& key,
                             const std::string& src, const std::string& at);

}  // namespace fb::gate
