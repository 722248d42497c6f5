#include "scenario/preset_file.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "core/data_paths.h"
#include "core/errors.h"
#include "core/text.h"
#include "scenario/json_strict.h"
#include "scenario/schema.h"

namespace fb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kRuleForce = "1/f_d";
constexpr const char* kRuleEq43 = "eq43";
constexpr const char* kRuleSigmaMax = "1/sigma_max";

[[noreturn]] void Fail(const std::string& source, const std::string& ptr, const std::string& msg) {
  throw InputErrorAt(source, ptr, msg);
}

void CheckKeys(const std::string& source, const json& obj, const std::string& ptr,
               const std::vector<std::string>& allowed) {
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
      Fail(source, ptr + "/" + PointerToken(it.key()),
           "unknown key" + DidYouMean(it.key(), allowed) +
               "; allowed keys here: " + NameList(allowed));
}

std::string ReadString(const std::string& source, const json& obj, const std::string& key,
                       bool required) {
  if (!obj.contains(key)) {
    if (required) Fail(source, "/" + key, "missing; every preset file has a " + key);
    return "";
  }
  if (!obj[key].is_string())
    Fail(source, "/" + key, "expected a string, got " + DescribeJson(obj[key]));
  return obj[key].get<std::string>();
}

bool IsValidPresetName(const std::string& s) {
  if (s.empty() || s.size() > 100 || !std::isalnum(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
      return false;
  return !IsPresetPath(s);
}

double ValueOf(const Preset& p, const std::string& name) {
  for (const PresetValue& v : p.values)
    if (v.name == name) return v.number;
  return 0.0;
}

bool HasValue(const Preset& p, const std::string& name) {
  return std::any_of(p.values.begin(), p.values.end(),
                     [&](const PresetValue& v) { return v.name == name; });
}

double Eq43(double m, double b, double T) { return (m + b * T) / (b * T); }

void ReadScaling(const std::string& source, const json& obj, const ParamTable& table, Preset* p) {
  const std::string ptr = "/scaling";
  if (!obj.is_object()) Fail(source, ptr, "expected an object, got " + DescribeJson(obj));
  CheckKeys(source, obj, ptr, {"force_N", "period_s", "rules", "derivation"});
  for (const char* key : {"force_N", "period_s"}) {
    const std::string kptr = ptr + "/" + key;
    if (!obj.contains(key)) Fail(source, kptr, "missing; the reference point of the values");
    if (!obj[key].is_number() || !(obj[key].get<double>() > 0.0))
      Fail(source, kptr, "expected a number > 0, got " + DescribeJson(obj[key]));
  }
  p->scaling.force_N = obj["force_N"].get<double>();
  p->scaling.period_s = obj["period_s"].get<double>();
  if (obj.contains("derivation")) {
    if (!obj["derivation"].is_string())
      Fail(source, ptr + "/derivation",
           "expected a string, got " + DescribeJson(obj["derivation"]));
    p->scaling.derivation = obj["derivation"].get<std::string>();
  }
  if (!obj.contains("rules") || !obj["rules"].is_object() || obj["rules"].empty())
    Fail(source, ptr + "/rules", "expected a non-empty object: parameter -> rule");
  std::string rules;
  for (const std::string& r : PresetScalingRules()) rules += (rules.empty() ? "" : ", ") + r;
  for (auto it = obj["rules"].begin(); it != obj["rules"].end(); ++it) {
    const std::string rptr = ptr + "/rules/" + PointerToken(it.key());
    const ParamSpec* spec = FindParam(table, it.key());
    if (!spec || spec->kind != ParamKind::kNumber)
      Fail(source, rptr, "not a number parameter of controller \"" + p->controller + "\"");
    if (!HasValue(*p, it.key()))
      Fail(source, rptr, "a scaled parameter needs its value at the reference point in /values");
    const auto& all = PresetScalingRules();
    if (!it->is_string() || std::find(all.begin(), all.end(), it->get<std::string>()) == all.end())
      Fail(source, rptr, "got " + DescribeJson(*it) + "; expected one of: " + rules);
    const std::string rule = it->get<std::string>();
    std::vector<std::string> needs;
    if (rule == kRuleEq43) needs = {"m_d_kg", "b_d_N_s_per_m"};
    if (rule == kRuleSigmaMax) needs = {"sigma_max"};
    for (const std::string& n : needs)
      if (!HasValue(*p, n)) Fail(source, rptr, "rule \"" + rule + "\" needs " + n + " in /values");
    p->scaling.rules.emplace_back(it.key(), rule);
  }
}

// The *.json files directly in dir, sorted; a folder that cannot be read is an InputError.
std::vector<std::string> PresetFilesIn(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir + ": preset folder not found (FORCEBENCH_PRESET_PATH, --presets)");
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code ec2;
    if (it->path().extension() == ".json" && !it->is_directory(ec2))
      files.push_back(it->path().string());
  }
  if (ec) throw InputError(dir + ": cannot read the preset folder (" + ec.message() + ")");
  std::sort(files.begin(), files.end());
  return files;
}

bool SameKey(const Preset& a, const Preset& b) {
  return a.name == b.name && a.controller == b.controller && a.mode == b.mode;
}

std::string KeyText(const Preset& p) {
  return "preset \"" + p.name + "\" for " + p.controller + (p.mode.empty() ? "" : " " + p.mode);
}

// The presets of one folder; two files defining the same preset are an error.
std::vector<Preset> LoadFolder(const std::string& dir,
                               const std::vector<SectionType>& controllers) {
  std::vector<Preset> out;
  for (const std::string& f : PresetFilesIn(dir)) {
    Preset p = LoadPresetFile(f, controllers);
    for (const Preset& q : out)
      if (SameKey(p, q))
        throw InputError(f + ": " + KeyText(p) + " is also defined by " + q.source +
                         "; one folder holds each preset once");
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

const std::vector<std::string>& PresetScalingRules() {
  static const std::vector<std::string> kRules = {kRuleForce, kRuleEq43, kRuleSigmaMax};
  return kRules;
}

double PresetScaleFactor(const Preset& p, const std::string& rule, const PresetTask& t) {
  if (rule == kRuleForce) return p.scaling.force_N / t.force_N;
  if (rule == kRuleEq43)
    return Eq43(t.m_d_kg, t.b_d_N_s_per_m, t.period_s) /
           Eq43(ValueOf(p, "m_d_kg"), ValueOf(p, "b_d_N_s_per_m"), p.scaling.period_s);
  if (rule == kRuleSigmaMax) return ValueOf(p, "sigma_max") / t.sigma_max;
  throw std::logic_error("unknown preset scaling rule " + rule);
}

Preset ReadPresetJson(const json& doc, const std::string& source,
                      const std::vector<SectionType>& controllers) {
  if (!doc.is_object()) Fail(source, "", "expected a preset object, got " + DescribeJson(doc));
  CheckKeys(source, doc, "", {"name", "controller", "mode", "derivation", "values", "scaling"});
  Preset p;
  p.source = source;
  p.name = ReadString(source, doc, "name", true);
  if (!IsValidPresetName(p.name))
    Fail(source, "/name",
         Quoted(p.name) +
             " is not a valid preset name; use 1-100 of A-Z a-z 0-9 . _ - starting with a letter "
             "or digit, not ending in .json");
  p.controller = ReadString(source, doc, "controller", true);
  const SectionType* entry = FindType(controllers, p.controller);
  if (!entry) Fail(source, "/controller", UnknownController(p.controller, controllers));
  const ParamTable& table = entry->table;
  p.mode = ReadString(source, doc, "mode", false);
  const ParamSpec* mode_spec = FindParam(table, "mode");
  if (!p.mode.empty()) {
    if (!mode_spec)
      Fail(source, "/mode", "controller \"" + p.controller + "\" has no mode; omit the key");
    if (std::find(mode_spec->choices.begin(), mode_spec->choices.end(), p.mode) ==
        mode_spec->choices.end())
      Fail(source, "/mode", Quoted(p.mode) + " is not allowed; expected " + mode_spec->RangeText());
  }
  p.rationale = ReadString(source, doc, "derivation", true);
  if (!doc.contains("values")) Fail(source, "/values", "missing; the parameter values");
  const json& values = doc["values"];
  if (!values.is_object())
    Fail(source, "/values", "expected an object, got " + DescribeJson(values));
  for (auto it = values.begin(); it != values.end(); ++it) {
    const std::string& key = it.key();
    const std::string kptr = "/values/" + PointerToken(key);
    const ParamSpec* spec = FindParam(table, key);
    if (key == "mode" && spec) Fail(source, kptr, "the mode is the file's own \"mode\" key");
    if (!spec) {
      std::string names;
      for (const ParamSpec& s : table)
        if (s.name != "mode") names += (names.empty() ? "" : ", ") + s.name;
      Fail(source, kptr,
           "not a parameter of controller \"" + p.controller +
               "\"; its "
               "parameters: " +
               names);
    }
    const json& v = it.value();
    switch (spec->kind) {
      case ParamKind::kChoice:
        if (!v.is_string()) Fail(source, kptr, "expected a string, got " + DescribeJson(v));
        if (std::find(spec->choices.begin(), spec->choices.end(), v.get<std::string>()) ==
            spec->choices.end())
          Fail(source, kptr,
               Quoted(v.get<std::string>()) + " is not allowed; expected " + spec->RangeText());
        p.values.emplace_back(key, v.get<std::string>(), true);
        break;
      case ParamKind::kString:
        if (!v.is_string() || v.get<std::string>().empty())
          Fail(source, kptr, "expected a non-empty string, got " + DescribeJson(v));
        p.values.emplace_back(key, v.get<std::string>(), true);
        break;
      case ParamKind::kBool:
        if (!v.is_boolean()) Fail(source, kptr, "expected true or false, got " + DescribeJson(v));
        p.values.emplace_back(key, v.get<bool>() ? 1.0 : 0.0);
        break;
      case ParamKind::kInteger:
      case ParamKind::kNumber: {
        if (!v.is_number()) Fail(source, kptr, "expected a number, got " + DescribeJson(v));
        if (spec->kind == ParamKind::kInteger && !v.is_number_integer())
          Fail(source, kptr, "expected a whole number, got " + v.dump());
        const double d = v.get<double>();
        if (!spec->InRange(d))
          Fail(source, kptr, NumberText(d) + " is out of range; allowed " + spec->RangeText());
        p.values.emplace_back(key, d);
        break;
      }
    }
  }
  // In the controller's declaration order (a parsed object is in key order).
  const auto index = [&](const std::string& name) {
    return std::find_if(table.begin(), table.end(),
                        [&](const ParamSpec& spec) { return spec.name == name; }) -
           table.begin();
  };
  std::stable_sort(
      p.values.begin(), p.values.end(),
      [&](const PresetValue& a, const PresetValue& b) { return index(a.name) < index(b.name); });
  if (doc.contains("scaling")) ReadScaling(source, doc["scaling"], table, &p);
  std::stable_sort(p.scaling.rules.begin(), p.scaling.rules.end(),
                   [&](const auto& a, const auto& b) { return index(a.first) < index(b.first); });
  return p;
}

Preset LoadPresetFile(const std::string& path, const std::vector<SectionType>& controllers) {
  return ReadPresetJson(LoadStrictJsonFile(path), path, controllers);
}

std::string ShippedPresetsDir() { return DataPath(Data::kPresets); }

std::vector<std::string> PresetSearchPath() {
  std::vector<std::string> dirs;
  const char* env = std::getenv("FORCEBENCH_PRESET_PATH");
  std::string rest = env ? env : "";
  while (!rest.empty()) {
    const auto colon = rest.find(':');
    const std::string d = rest.substr(0, colon);
    if (!d.empty() && std::find(dirs.begin(), dirs.end(), d) == dirs.end()) dirs.push_back(d);
    rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
  }
  const std::string shipped = ShippedPresetsDir();
  if (!shipped.empty() && std::find(dirs.begin(), dirs.end(), shipped) == dirs.end())
    dirs.push_back(shipped);
  return dirs;
}

void AddPresetFolder(const std::string& dir) {
  std::error_code ec;
  if (dir.empty() || !fs::is_directory(dir, ec))
    throw InputError("--presets " + dir + ": not a folder");
  if (dir.find(':') != std::string::npos)
    throw InputError("--presets " + dir + ": a preset folder's path may not contain ':'");
  const std::string abs = fs::absolute(dir, ec).lexically_normal().string();
  const char* env = std::getenv("FORCEBENCH_PRESET_PATH");
  const std::string value = abs + (env && *env ? ":" + std::string(env) : "");
  setenv("FORCEBENCH_PRESET_PATH", value.c_str(), 1);
}

PresetListing ListPresets(const std::vector<SectionType>& controllers) {
  PresetListing l;
  for (const std::string& dir : PresetSearchPath())
    for (Preset& p : LoadFolder(dir, controllers)) {
      const bool shadowed = std::any_of(l.presets.begin(), l.presets.end(),
                                        [&](const Preset& q) { return SameKey(p, q); });
      l.presets.push_back(std::move(p));
      l.shadowed.push_back(shadowed);
    }
  return l;
}

bool IsPresetPath(const std::string& ref) {
  return ref.size() >= 5 && ref.compare(ref.size() - 5, 5, ".json") == 0;
}

bool FindNamedPreset(const std::vector<SectionType>& controllers, const std::string& name,
                     const std::string& controller, const std::string& mode, Preset* out) {
  for (const std::string& dir : PresetSearchPath())
    for (Preset& p : LoadFolder(dir, controllers))
      if (p.name == name && p.controller == controller && (p.mode.empty() || p.mode == mode)) {
        *out = std::move(p);
        return true;
      }
  return false;
}

std::vector<std::string> PresetNamesFor(const std::vector<SectionType>& controllers,
                                        const std::string& controller, const std::string& mode) {
  std::vector<std::string> names;
  for (const std::string& dir : PresetSearchPath())
    for (const Preset& p : LoadFolder(dir, controllers))
      if (p.controller == controller && (p.mode.empty() || p.mode == mode)) names.push_back(p.name);
  return names;
}

std::string PresetPathFor(const std::string& ref, const std::string& source) {
  std::error_code ec;
  fs::path p(ref);
  if (p.is_relative() && fs::is_regular_file(source, ec)) p = fs::path(source).parent_path() / p;
  return fs::absolute(p, ec).lexically_normal().string();
}

}  // namespace fb
