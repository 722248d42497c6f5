#include "scenario/key_table.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/errors.h"
#include "core/text.h"
#include "scenario/json_strict.h"

namespace fb {

using json = nlohmann::json;

void KeyTableReader::Fail(const std::string& ptr, const std::string& msg) const {
  throw InputErrorAt(source_, ptr, msg);
}

void KeyTableReader::CheckKeys(const json& obj, const char* section, const std::string& ptr) const {
  if (!obj.is_object())
    Fail(ptr.empty() ? "/" : ptr, "expected an object, got " + DescribeJson(obj));
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool known = false;
    std::vector<std::string> allowed;
    for (const KeyDoc& k : *keys_) {
      if (std::strcmp(k.section, section) != 0) continue;
      allowed.push_back(k.key);
      if (it.key() == k.key) known = true;
    }
    if (!known)
      Fail(ptr + "/" + PointerToken(it.key()), "unknown key" + DidYouMean(it.key(), allowed) +
                                                   "; allowed keys here: " + NameList(allowed));
  }
  for (const KeyDoc& k : *keys_)
    if (std::strcmp(k.section, section) == 0 && k.def[0] == '\0' && !obj.contains(k.key))
      Fail(ptr + "/" + k.key, "required key is missing");
}

double KeyTableReader::Number(const json& j, const std::string& ptr) const {
  if (!j.is_number()) Fail(ptr, "expected a number, got " + DescribeJson(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) Fail(ptr, "expected a finite number");
  return v;
}

long long KeyTableReader::Integer(const json& j, const std::string& ptr, long long min,
                                  long long max) const {
  const std::string range =
      "a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (!j.is_number_integer()) Fail(ptr, "expected " + range + ", got " + DescribeJson(j));
  if (j.is_number_unsigned() && j.get<unsigned long long>() > static_cast<unsigned long long>(max))
    Fail(ptr, "expected " + range + ", got " + j.dump());
  const long long v = j.get<long long>();
  if (v < min || v > max) Fail(ptr, "expected " + range + ", got " + std::to_string(v));
  return v;
}

std::string KeyTableReader::String(const json& j, const std::string& ptr) const {
  if (!j.is_string()) Fail(ptr, "expected a string, got " + DescribeJson(j));
  return j.get<std::string>();
}

bool KeyTableReader::Bool(const json& j, const std::string& ptr) const {
  if (!j.is_boolean()) Fail(ptr, "expected true or false, got " + DescribeJson(j));
  return j.get<bool>();
}

std::string KeyTableReader::Pointer(const json& j, const std::string& ptr) const {
  const std::string p = String(j, ptr);
  if (p.empty() || p[0] != '/') Fail(ptr, "\"" + p + "\" is not a JSON pointer (/a/b)");
  try {
    (void)json::json_pointer(p);
  } catch (const json::exception&) {
    Fail(ptr, "\"" + p + "\" is not a valid JSON pointer");
  }
  return p;
}

const json& KeyTableReader::List(const json& j, const std::string& ptr) const {
  if (!j.is_array()) Fail(ptr, "expected a list, got " + DescribeJson(j));
  return j;
}

std::string KeyTableReader::OneOf(const json& j, const std::string& ptr,
                                  const std::vector<std::string>& allowed) const {
  const std::string v = String(j, ptr);
  std::string list;
  for (const std::string& a : allowed) {
    if (v == a) return v;
    list += (list.empty() ? "" : ", ") + a;
  }
  Fail(ptr, "\"" + v + "\" is not one of: " + list + DidYouMean(v, allowed));
}

std::vector<std::string> KeyTableReader::Strings(const json& j, const std::string& ptr) const {
  std::vector<std::string> out;
  for (const json& v : List(j, ptr)) out.push_back(String(v, ptr));
  return out;
}

std::string KeyTableReader::ExistingFile(const json& j, const std::string& ptr) const {
  namespace fs = std::filesystem;
  const fs::path f = String(j, ptr);
  const std::string path =
      (f.is_absolute() ? f : fs::path(source_).parent_path() / f).lexically_normal().string();
  if (!fs::is_regular_file(path)) Fail(ptr, "no such file: " + path);
  return path;
}

std::vector<Override> KeyTableReader::Overrides(const json& j, const std::string& ptr) const {
  if (!j.is_object()) Fail(ptr, "expected an object of pointer: value");
  std::vector<Override> out;
  for (auto it = j.begin(); it != j.end(); ++it)
    out.push_back({Pointer(json(it.key()), ptr + "/" + PointerToken(it.key())), it.value(),
                   ptr + "/" + PointerToken(it.key()) + " of " + source_});
  return out;
}

bool IsPlainName(const std::string& name, std::size_t max_length) {
  if (name.empty() || name.size() > max_length) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
      return false;
  return true;
}

void PrintKeyTables(std::FILE* out, const std::vector<KeyDoc>& keys,
                    const std::vector<std::pair<const char*, const char*>>& sections) {
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const auto& [section, title] = sections[i];
    if (i > 0) std::fprintf(out, "\n");  // between tables only: the page ends with one '\n'
    std::fprintf(out, "## %s\n\n| key | type | default | meaning |\n| --- | --- | --- | --- |\n",
                 title);
    for (const KeyDoc& k : keys) {
      if (std::strcmp(k.section, section) != 0) continue;
      const std::string def = k.def[0] == '\0'               ? "required"
                              : std::strcmp(k.def, "—") == 0 ? "—"
                                                             : std::string("`") + k.def + "`";
      std::fprintf(out, "| `%s` | %s | %s | %s |\n", k.key, k.type, def.c_str(), k.meaning);
    }
  }
}

}  // namespace fb
