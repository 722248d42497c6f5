#include "gate/inputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/errors.h"
#include "core/file_text.h"
#include "core/sha256.h"
#include "core/text.h"
#include "gate/json_read.h"

namespace fb::gate {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kScenarioFile = "scenario.resolved.json";
constexpr const char* kModelFile = "model.xml";

// A value as a change line shows it: as JSON writes it (0.1, not its 17 digits), on one line.
std::string Shown(const json& j) { return OneLine(j.dump(), 80); }
std::string ShownOr(const json& parent, const char* key) {
  return parent.contains(key) ? Shown(parent[key]) : "(none)";
}
// The first 12 hex digits: enough to tell two files apart in a note.
std::string ShortHash(const json& parent, const char* key) {
  if (!parent.contains(key) || !parent[key].is_string()) return "(none)";
  return parent[key].get<std::string>().substr(0, 12) + "…";
}

void DiffValues(const json& a, const json& b, const std::string& at,
                std::vector<std::string>* out) {
  if (a.is_object() && b.is_object()) {
    std::vector<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.push_back(k);
    for (const auto& [k, v] : b.items())
      if (!a.contains(k)) keys.push_back(k);
    std::sort(keys.begin(), keys.end());
    for (const std::string& k : keys) {
      const std::string p = at + "/" + PointerToken(k);
      if (!a.contains(k))
        out->push_back(p + ": (none) → " + Shown(b[k]));
      else if (!b.contains(k))
        out->push_back(p + ": " + Shown(a[k]) + " → (none)");
      else
        DiffValues(a[k], b[k], p, out);
    }
    return;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (size_t i = 0; i < a.size(); ++i) DiffValues(a[i], b[i], at + "/" + std::to_string(i), out);
    return;
  }
  if (CanonicalJson(a) != CanonicalJson(b))
    out->push_back((at.empty() ? "/" : at) + ": " + Shown(a) + " → " + Shown(b));
}

void CheckHash(const json& j, const char* key, const std::string& src, const std::string& at) {
  if (!j.contains(key)) return;
  const json& v = j[key];
  const bool ok = v.is_string() && v.get<std::string>().size() == 64 &&
                  v.get<std::string>().find_first_not_of("0123456789abcdef") == std::string::npos;
  if (!ok)
    throw InputErrorAt(
        src, at + "/" + key,
        "expected a SHA-256 (64 lower-case hex digits), got " + OneLine(v.dump(), 80));
}

void CheckString(const json& j, const char* key, const std::string& src, const std::string& at) {
  if (j.contains(key) && !j[key].is_string())
    throw InputErrorAt(src, at + "/" + key, "expected a string, got " + OneLine(j[key].dump(), 80));
}

}  // namespace

std::string CanonicalJson(const json& j) {
  switch (j.type()) {
    case json::value_t::object: {
      std::vector<std::string> keys;
      for (const auto& [k, v] : j.items()) keys.push_back(k);
      std::sort(keys.begin(), keys.end());
      std::string s = "{";
      for (size_t i = 0; i < keys.size(); ++i)
        s += (i ? "," : "") + json(keys[i]).dump() + ":" + CanonicalJson(j[keys[i]]);
      return s + "}";
    }
    case json::value_t::array: {
      std::string s = "[";
      for (size_t i = 0; i < j.size(); ++i) s += (i ? "," : "") + CanonicalJson(j[i]);
      return s + "]";
    }
    case json::value_t::number_float: {
      const double v = j.get<double>();
      // 2^53: every whole number below it is exact in a double.
      if (std::isfinite(v) && v == std::trunc(v) && std::fabs(v) < 9007199254740992.0)
        return std::to_string(static_cast<long long>(v));
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.17g", v);
      return buf;
    }
    default:
      return j.dump();  // null, booleans, strings, integers
  }
}

const std::vector<std::string>& UnfingerprintedScenarioPointers() {
  static const std::vector<std::string> kPointers = {"/name", "/description", "/outputs",
                                                     "/control/controller/preset"};
  return kPointers;
}

json ReadRunInputs(const std::string& folder, const json& metrics, const JsonLoader& load,
                   std::vector<std::string>* missing) {
  json in = json::object();
  const fs::path dir(folder);
  const fs::path scenario = dir / kScenarioFile, model = dir / kModelFile;
  if (fs::is_regular_file(scenario)) {
    json s = load(scenario.string());
    if (!s.is_object()) throw InputError(scenario.string() + ": expected a JSON object");
    for (const std::string& p : UnfingerprintedScenarioPointers()) {
      const json::json_pointer ptr(p);
      if (s.contains(ptr)) s.at(ptr.parent_pointer()).erase(ptr.back());
    }
    in["scenario_sha256"] = Sha256Hex(CanonicalJson(s));
    in["scenario"] = s;
  } else if (missing) {
    missing->push_back(kScenarioFile);
  }
  if (fs::is_regular_file(model))
    in["model_sha256"] = Sha256Hex(FileText(model.string()));
  else if (missing)
    missing->push_back(kModelFile);
  json c = json::object();
  const MetricValue type = Lookup(metrics, "/controller/type");
  if (type.kind == MetricValue::kString) c["type"] = type.text;
  // The plugin's file name, not its path: the same build checked out elsewhere is the same.
  const MetricValue plugin = Lookup(metrics, "/controller/plugin");
  if (plugin.kind == MetricValue::kString) c["plugin"] = fs::path(plugin.text).filename().string();
  const MetricValue sha = Lookup(metrics, "/controller/plugin_sha256");
  if (sha.kind == MetricValue::kString && !sha.text.empty()) c["plugin_sha256"] = sha.text;
  if (!c.empty()) in["controller"] = c;
  for (const char* k : {"forcebench_version", "mujoco_version"}) {
    const json::json_pointer p(std::string("/context/") + k);
    if (metrics.contains(p)) in[k] = metrics.at(p);
  }
  return in;
}

InputSet ReadInputs(const RunSet& runs, const std::map<std::string, std::string>& folders,
                    const JsonLoader& load) {
  InputSet out;
  for (const auto& [name, doc] : runs) {
    const auto f = folders.find(name);
    if (f != folders.end()) out[name] = ReadRunInputs(f->second, doc, load);
  }
  return out;
}

void CheckInputs(const json& j, const std::string& src, const std::string& at) {
  if (!j.is_object()) throw InputErrorAt(src, at, "expected the run's inputs (an object)");
  OnlyKeys(j,
           {"scenario_sha256", "scenario", "model_sha256", "controller", "forcebench_version",
            "mujoco_version"},
           src, at);
  CheckHash(j, "scenario_sha256", src, at);
  CheckHash(j, "model_sha256", src, at);
  if (j.contains("scenario") && !j["scenario"].is_object())
    throw InputErrorAt(src, at + "/scenario", "expected the resolved scenario (an object)");
  if (j.contains("controller")) {
    const json& c = j["controller"];
    const std::string cat = at + "/controller";
    if (!c.is_object()) throw InputErrorAt(src, cat, "expected {type, plugin, plugin_sha256}");
    OnlyKeys(c, {"type", "plugin", "plugin_sha256"}, src, cat);
    CheckString(c, "type", src, cat);
    CheckString(c, "plugin", src, cat);
    CheckHash(c, "plugin_sha256", src, cat);
  }
  CheckString(j, "forcebench_version", src, at);
  if (j.contains("mujoco_version") && !j["mujoco_version"].is_number_integer() &&
      !j["mujoco_version"].is_string())
    throw InputErrorAt(src, at + "/mujoco_version", "expected MuJoCo's version number");
}

std::vector<std::string> DiffInputs(const json& rec, const json& cur) {
  std::vector<std::string> out;
  const json none = json::object();
  if (rec.value("scenario_sha256", "") != cur.value("scenario_sha256", "")) {
    // Both sides hold the scenario: its pointers say what changed; else (or when only the hash
    // was edited) the file's hash does.
    if (rec.contains("scenario") && cur.contains("scenario"))
      DiffValues(rec["scenario"], cur["scenario"], "", &out);
    if (out.empty())
      out.push_back(std::string(kScenarioFile) + ": sha256 " + ShortHash(rec, "scenario_sha256") +
                    " → " + ShortHash(cur, "scenario_sha256"));
  }
  if (rec.value("model_sha256", "") != cur.value("model_sha256", ""))
    out.push_back(std::string(kModelFile) + ": sha256 " + ShortHash(rec, "model_sha256") + " → " +
                  ShortHash(cur, "model_sha256"));
  const json& rc = rec.contains("controller") ? rec["controller"] : none;
  const json& cc = cur.contains("controller") ? cur["controller"] : none;
  for (const char* k : {"type", "plugin"})
    if (rc.value(k, json()) != cc.value(k, json()))
      out.push_back(std::string("controller ") + k + ": " + ShownOr(rc, k) + " → " +
                    ShownOr(cc, k));
  if (rc.value("plugin_sha256", "") != cc.value("plugin_sha256", ""))
    out.push_back("controller plugin sha256: " + ShortHash(rc, "plugin_sha256") + " → " +
                  ShortHash(cc, "plugin_sha256"));
  if (rec.value("forcebench_version", json()) != cur.value("forcebench_version", json()))
    out.push_back("forcebench version: " + ShownOr(rec, "forcebench_version") + " → " +
                  ShownOr(cur, "forcebench_version"));
  if (rec.value("mujoco_version", json()) != cur.value("mujoco_version", json()))
    out.push_back("MuJoCo version: " + ShownOr(rec, "mujoco_version") + " → " +
                  ShownOr(cur, "mujoco_version"));
  return out;
}

}  // namespace fb::gate
