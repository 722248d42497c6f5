#include "gate/json_read.h"

#include "core/errors.h"

namespace fb::gate {

using nlohmann::json;

std::string PointerToken(const std::string& key) {
  std::string out;
  for (char c : key)
    out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

void OnlyKeys(const json& j, const std::set<std::string>& allowed, const std::string& src,
              const std::string& at) {
  for (const auto& [k, v] : j.items())
    if (!allowed.count(k)) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputErrorAt(src, at + "/" + PointerToken(k), "unknown key (allowed: " + list + ")");
    }
}

const json& Object(const json& parent, const std::string& key, const std::string& src,
                   const std::string& at) {
  if (!parent.contains(key)) throw InputErrorAt(src, at + "/" + key, "missing (an object)");
  const json& j = parent.at(key);
  if (!j.is_object())
    throw InputErrorAt(src, at + "/" + key, "expected an object, got " + j.dump());
  return j;
}

}  // namespace fb::gate
