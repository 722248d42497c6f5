#include "gate/results.h"

#include <algorithm>
#include <filesystem>

#include "core/errors.h"
#include "core/text.h"

namespace fb::gate {
namespace fs = std::filesystem;

void AddRun(RunSet& runs, const nlohmann::json& m, const std::string& source) {
  if (!m.is_object()) throw InputError(source + ": a metrics document must be a JSON object");
  const auto v = m.find("schema_version");
  if (v == m.end() || !v->is_number_integer() || *v < 1 || *v > 3)
    throw InputErrorAt(source, "/schema_version",
                       "expected metrics schema_version 1, 2 or 3, got " +
                           (v == m.end() ? std::string("none") : v->dump()));
  const auto name = m.find("name");
  if (name == m.end() || !name->is_string() || name->get<std::string>().empty())
    throw InputErrorAt(source, "/name", "expected the run's name (a non-empty string)");
  const std::string n = name->get<std::string>();
  if (runs.count(n)) throw InputError(source + ": run " + n + " appears twice in the results");
  runs[n] = m;
}

RunSet LoadResults(const std::vector<std::string>& paths, const JsonLoader& load,
                   std::map<std::string, std::string>* folders) {
  RunSet runs;
  auto add = [&](const std::string& f) {
    const nlohmann::json doc = load(f);
    AddRun(runs, doc, f);
    if (folders) (*folders)[doc["name"].get<std::string>()] = fs::path(f).parent_path().string();
  };
  for (const std::string& p : paths) {
    if (fs::is_regular_file(fs::path(p) / "metrics.json")) {
      add((fs::path(p) / "metrics.json").string());
      continue;
    }
    if (!fs::is_directory(p))
      throw InputError(p + ": not a run folder (no metrics.json) nor a folder of run folders");
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(p))
      if (e.is_directory() && fs::is_regular_file(e.path() / "metrics.json"))
        files.push_back((e.path() / "metrics.json").string());
    if (files.empty()) throw InputError(p + ": the folder holds no run folder with metrics.json");
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) add(f);
  }
  return runs;
}

MetricValue Lookup(const nlohmann::json& doc, const std::string& pointer) {
  MetricValue v;
  const nlohmann::json::json_pointer ptr(pointer);
  if (!doc.contains(ptr)) return v;
  const nlohmann::json& j = doc.at(ptr);
  if (j.is_null()) {
    v.kind = MetricValue::kNull;
  } else if (j.is_number()) {
    v.kind = MetricValue::kNumber;
    v.number = j.get<double>();
  } else if (j.is_string()) {
    v.kind = MetricValue::kString;
    v.text = j.get<std::string>();
  } else {
    v.kind = MetricValue::kOther;
    v.text = j.dump();
  }
  return v;
}

std::string ValueText(const MetricValue& v) {
  switch (v.kind) {
    case MetricValue::kMissing:
      return "missing";
    case MetricValue::kNull:
      return "null";
    case MetricValue::kNumber:
      return NumberText(v.number, 6);
    case MetricValue::kString:
      return v.text;
    case MetricValue::kOther:
      return v.text;
  }
  return "";
}

bool IsUngatedPointer(const std::string& pointer) {
  for (const char* root : {"/timing", "/context"}) {
    const std::string r = root;
    if (pointer == r || pointer.rfind(r + "/", 0) == 0) return true;
  }
  return false;
}

void CheckGatedPointer(const std::string& pointer, const std::string& source,
                       const std::string& where) {
  if (pointer.empty() || pointer[0] != '/')
    throw InputErrorAt(
        source, where,
        "\"" + pointer + "\" is not a JSON pointer into metrics.json (starts with /)");
  try {
    (void)nlohmann::json::json_pointer(pointer);
  } catch (const nlohmann::json::exception&) {
    throw InputErrorAt(source, where, "\"" + pointer + "\" is not a valid JSON pointer");
  }
  if (IsUngatedPointer(pointer))
    throw InputErrorAt(source, where,
                       pointer +
                           " is under /timing or /context, which the gate never compares "
                           "(they depend on the machine, not on the controller)");
}

}  // namespace fb::gate
