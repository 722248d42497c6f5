// Strict JSON files described by a key table (sweep files, tune files): one row per key a file
// may hold. The file's reader rejects every other key, and the file's Markdown reference is
// printed from the same rows, so the two cannot drift apart. Every failure is an InputError
// "<source>: <JSON pointer>: <message>".
#pragma once

#include <cstddef>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "scenario/scenario.h"

namespace fb {

struct KeyDoc {
  const char* section;  // "" = top level, else the table's name for it: "axes[]", "range", ...
  const char* key;
  const char* type;
  const char* def;  // "" = required; "—" = none (optional, or required in some cases only)
  const char* meaning;
};

// Reads the values of one file against its key table.
class KeyTableReader {
 public:
  KeyTableReader(std::string source, const std::vector<KeyDoc>& keys)
      : source_(std::move(source)), keys_(&keys) {}

  const std::string& source() const { return source_; }
  [[noreturn]] void Fail(const std::string& ptr, const std::string& msg) const;

  // obj is an object whose every key is a row of section and which holds the section's
  // required keys.
  void CheckKeys(const nlohmann::json& obj, const char* section, const std::string& ptr) const;

  double Number(const nlohmann::json& j, const std::string& ptr) const;  // finite
  long long Integer(const nlohmann::json& j, const std::string& ptr, long long min,
                    long long max) const;
  std::string String(const nlohmann::json& j, const std::string& ptr) const;
  bool Bool(const nlohmann::json& j, const std::string& ptr) const;
  std::string Pointer(const nlohmann::json& j, const std::string& ptr) const;  // "/a/b"
  const nlohmann::json& List(const nlohmann::json& j, const std::string& ptr) const;
  std::string OneOf(const nlohmann::json& j, const std::string& ptr,
                    const std::vector<std::string>& allowed) const;
  std::vector<std::string> Strings(const nlohmann::json& j, const std::string& ptr) const;
  // A file named relative to the source's folder (or absolute), resolved; it must exist.
  std::string ExistingFile(const nlohmann::json& j, const std::string& ptr) const;
  // An object of JSON pointer → value (a file's `set`), each pointer checked.
  std::vector<Override> Overrides(const nlohmann::json& j, const std::string& ptr) const;

 private:
  std::string source_;
  const std::vector<KeyDoc>* keys_;
};

// 1 to max_length letters, digits, '.', '_' or '-' (a name that is also a folder name).
bool IsPlainName(const std::string& name, std::size_t max_length);

// The reference's tables: for each {section, title}, "## title" and a table of its rows.
void PrintKeyTables(std::FILE* out, const std::vector<KeyDoc>& keys,
                    const std::vector<std::pair<const char*, const char*>>& sections);

}  // namespace fb
