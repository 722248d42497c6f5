// Strict scenario loading: unknown keys, wrong types, out-of-range values and cross-field
// inconsistencies are errors naming the JSON pointer and the allowed range, so that a user
// finds the mistake from the message alone.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

#include "core/data_paths.h"
#include "core/errors.h"
#include "core/patterns.h"
#include "core/text.h"
#include "core/ticks.h"
#include "scenario/json_strict.h"
#include "scenario/preset_file.h"
#include "scenario/scenario.h"

namespace fb {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

std::string Number(double v) { return NumberText(v); }

// ptr is prefix itself or lies below it.
bool Covers(const std::string& prefix, const std::string& ptr) {
  return ptr.compare(0, prefix.size(), prefix) == 0 &&
         (ptr.size() == prefix.size() || ptr[prefix.size()] == '/');
}

bool IsVariantsPointer(const std::string& ptr) { return Covers("/variants", ptr); }

// "--set /task/force_N", or where else the override comes from.
std::string OverrideName(const Override& o) {
  return o.origin.empty() ? "--set " + o.pointer : o.origin;
}

// Where a message points. A value a variant brought into the merged document is blamed on
// /variants/N/...; a value from --set says so.
class Context {
 public:
  Context(std::string source, const std::vector<Override>& overrides) : source_(std::move(source)) {
    for (const Override& o : overrides) overridden_.push_back({o.pointer, OverrideName(o)});
  }

  // The same context for the merged document of variant `index`, whose values at the pointers
  // in `from_variant` (and below them) are the variant's own.
  Context ForVariant(std::size_t index, std::vector<std::string> from_variant) const {
    Context c = *this;
    c.variant_prefix_ = "/variants/" + std::to_string(index);
    c.from_variant_ = std::move(from_variant);
    return c;
  }

  [[noreturn]] void Fail(const std::string& ptr, const std::string& msg) const {
    std::string shown = ptr;
    const auto covered = [&](const std::vector<std::string>& list, const std::string& p) {
      return std::any_of(list.begin(), list.end(),
                         [&](const std::string& prefix) { return Covers(prefix, p); });
    };
    // A --set outside /variants is applied after the merge: its value wins over the variant's.
    std::vector<std::string> after_merge;
    for (const auto& [o, origin] : overridden_)
      if (!IsVariantsPointer(o)) after_merge.push_back(o);
    if (!variant_prefix_.empty() && !covered(after_merge, ptr) && covered(from_variant_, ptr))
      shown = variant_prefix_ + ptr;
    std::string m = msg;
    // The value comes from an override when it wrote the value, or wrote something inside it;
    // the last one applied wins.
    for (auto o = overridden_.rbegin(); o != overridden_.rend(); ++o)
      if (Covers(o->first, shown) || (!shown.empty() && Covers(shown, o->first))) {
        m += " (the value comes from " + o->second + ")";
        break;
      }
    throw InputErrorAt(source_, shown, m);
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::vector<std::pair<std::string, std::string>> overridden_;  // (pointer, where it came from)
  std::string variant_prefix_;  // "/variants/N" while validating variant N, else ""
  std::vector<std::string> from_variant_;
};

std::vector<std::string> KeyNames(const ParamTable& table, const std::vector<std::string>& extra) {
  std::vector<std::string> names = extra;
  for (const ParamSpec& p : table) names.push_back(p.name);
  return names;
}

// "unknown key (did you mean duration_s?); allowed keys here: force_N, ..."
std::string UnknownKey(const std::string& key, const std::vector<std::string>& allowed) {
  return "unknown key" + DidYouMean(key, allowed) + "; allowed keys here: " + NameList(allowed);
}

void ExpectObject(const Context& cx, const json& j, const std::string& ptr) {
  if (!j.is_object()) cx.Fail(ptr, "expected an object, got " + DescribeJson(j));
}

// Reads the keys of obj declared in table into values; keys listed in extra are skipped.
void ReadTable(const Context& cx, const json& obj, const ParamTable& table, const std::string& ptr,
               ParamValues* values, const std::vector<std::string>& extra = {}) {
  ExpectObject(cx, obj, ptr);
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string& key = it.key();
    if (std::find(extra.begin(), extra.end(), key) != extra.end()) continue;
    const std::string kptr = ptr + "/" + PointerToken(key);
    const ParamSpec* spec = FindParam(table, key);
    if (!spec) cx.Fail(kptr, UnknownKey(key, KeyNames(table, extra)));
    const json& v = it.value();
    switch (spec->kind) {
      case ParamKind::kChoice: {
        if (!v.is_string()) cx.Fail(kptr, "expected a string, got " + DescribeJson(v));
        const std::string s = v.get<std::string>();
        if (std::find(spec->choices.begin(), spec->choices.end(), s) == spec->choices.end())
          cx.Fail(kptr, "\"" + s + "\" is not allowed; expected " + spec->RangeText() +
                            DidYouMean(s, spec->choices));
        values->SetChoice(key, s);
        break;
      }
      case ParamKind::kString:
        if (!v.is_string() || v.get<std::string>().empty())
          cx.Fail(kptr, "expected a non-empty string, got " + DescribeJson(v));
        values->SetChoice(key, v.get<std::string>());
        break;
      case ParamKind::kBool:
        if (!v.is_boolean()) cx.Fail(kptr, "expected true or false, got " + DescribeJson(v));
        values->SetNum(key, v.get<bool>() ? 1.0 : 0.0);
        break;
      case ParamKind::kInteger:
      case ParamKind::kNumber: {
        if (!v.is_number()) cx.Fail(kptr, "expected a number, got " + DescribeJson(v));
        if (spec->kind == ParamKind::kInteger && !v.is_number_integer())
          cx.Fail(kptr, "expected a whole number, got " + v.dump());
        const double d = v.get<double>();
        if (!spec->InRange(d))
          cx.Fail(kptr, Number(d) + " is out of range; allowed " + spec->RangeText());
        values->SetNum(key, d);
        break;
      }
    }
  }
}

ordered_json TableToJson(const ParamValues& values, const ParamTable& table) {
  ordered_json o = ordered_json::object();
  for (const ParamSpec& p : table) {
    switch (p.kind) {
      case ParamKind::kChoice:
      case ParamKind::kString:
        o[p.name] = values.Choice(p.name);
        break;
      case ParamKind::kBool:
        o[p.name] = values.Bool(p.name);
        break;
      case ParamKind::kInteger:
        o[p.name] = static_cast<long long>(values.Num(p.name));
        break;
      case ParamKind::kNumber:
        o[p.name] = values.Num(p.name);
        break;
    }
  }
  return o;
}

const json& Member(const json& doc, const std::string& key) {
  static const json kEmpty = json::object();
  auto it = doc.find(key);
  return it == doc.end() ? kEmpty : *it;
}

// A section whose table depends on its "type" key.
Section ReadTyped(const Context& cx, const json& doc, const std::string& key,
                  const std::vector<SectionType>& types, const std::string& default_type,
                  ordered_json* echo) {
  const std::string ptr = "/" + key;
  const json& obj = Member(doc, key);
  ExpectObject(cx, obj, ptr);
  Section s;
  s.type = default_type;
  if (obj.contains("type")) {
    if (!obj["type"].is_string()) cx.Fail(ptr + "/type", "expected a string");
    s.type = obj["type"].get<std::string>();
  }
  const SectionType* t = FindType(types, s.type);
  if (!t) {
    const std::vector<std::string> names = TypeNames(types);
    cx.Fail(ptr + "/type", "unknown type " + Quoted(s.type) + DidYouMean(s.type, names) +
                               "; expected one of: " + NameList(names));
  }
  ParamValues values = ParamValues::Defaults(t->table);
  ReadTable(cx, obj, t->table, ptr, &values, {"type"});
  s.config = t->bind(values);
  ordered_json e = ordered_json::object();
  e["type"] = s.type;
  e.update(TableToJson(values, t->table));
  (*echo)[key] = e;
  return s;
}

// Runs a section's cross-field check, naming "<ptr>/<key>" on failure.
void CheckSection(const Context& cx, const SectionType& t, const std::any& config,
                  const SectionContext& sx, const std::string& ptr) {
  if (!t.check) return;
  const std::string err = t.check(config, sx);
  if (err.empty()) return;
  const auto colon = err.find(": ");
  cx.Fail(ptr + "/" + err.substr(0, colon), err.substr(colon + 2));
}

ParamValues ReadPlain(const Context& cx, const json& doc, const std::string& key,
                      const ParamTable& table, ordered_json* echo,
                      const std::vector<std::string>& extra = {}) {
  ParamValues v = ParamValues::Defaults(table);
  ReadTable(cx, Member(doc, key), table, "/" + key, &v, extra);
  (*echo)[key] = TableToJson(v, table);
  return v;
}

// A section without a type whose struct is registered from above.
Section ReadRegistered(const Context& cx, const json& doc, const std::string& key,
                       const SectionType& t, ordered_json* echo) {
  Section s;
  s.config = t.bind(ReadPlain(cx, doc, key, t.table, echo));
  return s;
}

// The preset the scenario names (by name, or by the path of its file), for its controller.
Preset FindPreset(const Context& cx, const ScenarioSchema& schema, const std::string& ref,
                  const std::string& controller, const std::string& mode, const std::string& ptr) {
  Preset p;
  if (IsPresetPath(ref)) {
    p = LoadPresetFile(PresetPathFor(ref, cx.source()), schema.controllers);
    if (p.controller != controller || (!p.mode.empty() && p.mode != mode))
      cx.Fail(ptr, "preset file " + Quoted(ref) + " is for controller \"" + p.controller + "\"" +
                       (p.mode.empty() ? "" : " in mode \"" + p.mode + "\"") + ", not \"" +
                       controller + "\"" + (mode.empty() ? "" : " in mode \"" + mode + "\""));
    return p;
  }
  if (!FindNamedPreset(schema.controllers, ref, controller, mode, &p))
    cx.Fail(ptr, "no preset " + Quoted(ref) + " for controller \"" + controller + "\"" +
                     (mode.empty() ? "" : " in mode \"" + mode + "\"") +
                     DidYouMean(ref, PresetNamesFor(schema.controllers, controller, mode)) +
                     " (forcebench list shows the presets" +
                     (ShippedPresetsDir().empty() ? "; " + DataNotFound(Data::kPresets) : "") +
                     ")");
  return p;
}

// Sets the values the preset's scaling rules derive from this scenario, for every scaled
// parameter the scenario does not set itself.
void ApplyScaling(const Context& cx, const Preset& preset, const json& obj, const ParamTable& table,
                  const std::string& ptr, const TaskParams& task, double period_s,
                  ParamValues* values, std::vector<ScaledPresetValue>* scaled) {
  PresetTask t;
  t.force_N = task.force_N;
  t.period_s = period_s;
  const auto num = [&](const char* n) { return FindParam(table, n) ? values->Num(n) : 0.0; };
  t.m_d_kg = num("m_d_kg");
  t.b_d_N_s_per_m = num("b_d_N_s_per_m");
  t.sigma_max = num("sigma_max");
  for (const auto& [name, rule] : preset.scaling.rules) {
    if (obj.contains(name)) continue;
    ScaledPresetValue v;
    v.name = name;
    v.rule = rule;
    v.factor = PresetScaleFactor(preset, rule, t);
    double base = 0.0;
    for (const PresetValue& pv : preset.values)
      if (pv.name == name) base = pv.number;
    v.value = base * v.factor;
    const ParamSpec* spec = FindParam(table, name);
    if (!std::isfinite(v.value) || !spec->InRange(v.value))
      cx.Fail(ptr + "/" + name, Number(v.value) + " (preset " + Quoted(preset.name) +
                                    " scaled by " + rule + ") is out of range; allowed " +
                                    spec->RangeText());
    values->SetNum(name, v.value);
    scaled->push_back(v);
  }
}

ControllerSection ReadController(const Context& cx, const ScenarioSchema& schema,
                                 const json& control, const SectionContext& sx,
                                 const TaskParams& task, ordered_json* echo) {
  const std::string ptr = "/control/controller";
  if (!control.contains("controller")) cx.Fail(ptr, "missing; a scenario names its controller");
  const json& obj = control["controller"];
  ExpectObject(cx, obj, ptr);
  if (!obj.contains("type") || !obj["type"].is_string())
    cx.Fail(ptr + "/type", "missing or not a string; expected a controller name");
  ControllerSection c;
  c.type = obj["type"].get<std::string>();
  const SectionType* entry = FindType(schema.controllers, c.type);
  if (!entry) cx.Fail(ptr + "/type", UnknownController(c.type, schema.controllers));
  const ParamTable& table = entry->table;
  ParamValues values = ParamValues::Defaults(table);
  Preset preset;
  if (obj.contains("preset")) {
    if (!obj["preset"].is_string() || obj["preset"].get<std::string>().empty())
      cx.Fail(ptr + "/preset", "expected a preset name or a preset file (*.json)");
    const std::string ref = obj["preset"].get<std::string>();
    std::string mode;
    if (FindParam(table, "mode")) {
      mode = values.Choice("mode");
      if (obj.contains("mode") && obj["mode"].is_string()) {
        // A mode that does not exist is the mode's fault, not the preset's.
        mode = obj["mode"].get<std::string>();
        const ParamSpec* spec = FindParam(table, "mode");
        if (std::find(spec->choices.begin(), spec->choices.end(), mode) == spec->choices.end())
          cx.Fail(ptr + "/mode", Quoted(mode) + " is not allowed; expected " + spec->RangeText());
      }
    }
    preset = FindPreset(cx, schema, ref, c.type, mode, ptr + "/preset");
    c.preset = IsPresetPath(ref) ? preset.source : ref;
    c.preset_source = preset.source;
    for (const PresetValue& pv : preset.values) {
      if (pv.choice.empty())
        values.SetNum(pv.name, pv.number);
      else
        values.SetChoice(pv.name, pv.choice);
    }
  }
  ReadTable(cx, obj, table, ptr, &values, {"type", "preset"});
  ApplyScaling(cx, preset, obj, table, ptr, task, sx.period_s, &values, &c.scaled);
  if (FindParam(table, "mode")) c.mode = values.Choice("mode");
  c.config = entry->bind(values);
  CheckSection(cx, *entry, c.config, sx, ptr);
  ordered_json e = ordered_json::object();
  e["type"] = c.type;
  if (!c.preset.empty()) e["preset"] = c.preset;
  e.update(TableToJson(values, table));
  (*echo)["controller"] = e;
  return c;
}

// 1-100 characters of A-Z a-z 0-9 . _ -, starting with a letter or digit: safe as a folder name.
bool IsValidName(const std::string& s) {
  if (s.empty() || s.size() > 100 || !std::isalnum(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
      return false;
  return true;
}

std::string ReadName(const Context& cx, const json& j, const std::string& ptr) {
  if (!j.is_string()) cx.Fail(ptr, "expected a string, got " + DescribeJson(j));
  const std::string s = j.get<std::string>();
  if (!IsValidName(s))
    cx.Fail(ptr, Quoted(s) +
                     " is not a valid name; use 1-100 of A-Z a-z 0-9 . _ - "
                     "starting with a letter or digit");
  return s;
}

const std::vector<std::string>& SectionKeys() {
  static const std::vector<std::string> kKeys = {"plant", "workpiece", "physics", "control",
                                                 "task",  "sensor",    "metrics", "outputs"};
  return kKeys;
}

Scenario Validate(const Context& cx, const ScenarioSchema& schema, const json& doc,
                  const std::string& run_name) {
  Scenario s;
  s.source = cx.source();
  s.name = run_name;
  ordered_json& r = s.resolved;
  r["schema_version"] = kSchemaVersion;
  r["name"] = s.name;
  if (doc.contains("description")) {
    if (!doc["description"].is_string())
      cx.Fail("/description", "expected a string, got " + DescribeJson(doc["description"]));
    s.description = doc["description"].get<std::string>();
    // Text from a file is UTF-8 by then (the parser checks); text handed in by a caller may
    // not be, and the resolved echo could not be written.
    if (!IsValidUtf8(s.description)) cx.Fail("/description", "not valid UTF-8 text");
  }
  r["description"] = s.description;
  if (doc.contains("seed")) {
    const json& j = doc["seed"];
    // -0 is a whole number equal to 0 (the parser keeps it as a signed integer).
    if (j.is_number_unsigned())
      s.seed = j.get<std::uint64_t>();
    else if (j.is_number_integer() && j.get<std::int64_t>() == 0)
      s.seed = 0;
    else
      cx.Fail("/seed",
              "expected a whole number in [0, 18446744073709551615], got " + DescribeJson(j));
  }
  r["seed"] = s.seed;

  s.plant = ReadTyped(cx, doc, "plant", schema.plants, "slider", &r);
  s.workpiece = ReadTyped(cx, doc, "workpiece", schema.workpieces, "spring_plate", &r);
  s.physics = FromValues<PhysicsParams>(ReadPlain(cx, doc, "physics", schema.physics.table, &r));
  s.control = FromValues<ControlParams>(
      ReadPlain(cx, doc, "control", schema.control.table, &r, {"controller"}));
  const SectionContext sx{s.period_s(), s.timestep_s()};
  // The task comes first: a scaled preset needs f_d (the echo keeps its order of sections).
  ordered_json task_echo;
  s.task = FromValues<TaskParams>(ReadPlain(cx, doc, "task", schema.task.table, &task_echo));
  s.controller = ReadController(cx, schema, Member(doc, "control"), sx, s.task, &r["control"]);
  r["task"] = task_echo["task"];
  s.sensor = ReadRegistered(cx, doc, "sensor", schema.sensor, &r);
  s.metrics = ReadRegistered(cx, doc, "metrics", schema.metrics, &r);
  s.outputs = ReadRegistered(cx, doc, "outputs", schema.outputs, &r);

  // Cross-field rules.
  const double T = s.period_s(), dt = s.timestep_s();
  if (ExactRatio(T, dt) == 0)
    cx.Fail("/physics/timestep_s", Number(dt) + " does not divide the control period " + Number(T) +
                                       " into a whole number of substeps");
  const double delay = s.control.command_delay_s;
  if (delay > 0 && (ExactRatio(delay, dt) == 0 || ExactRatio(delay, dt) >= ExactRatio(T, dt)))
    cx.Fail("/control/command_delay_s", Number(delay) + " is not a whole number of timesteps (" +
                                            Number(dt) + " s) below the control period " +
                                            Number(T));
  const double duration = s.task.duration_s;
  if (ExactRatio(duration, T) == 0)
    cx.Fail("/task/duration_s",
            Number(duration) + " is not a whole number of control periods (" + Number(T) + " s)");
  if (s.task.tracking_start_s > duration)
    cx.Fail("/task/tracking_start_s",
            Number(s.task.tracking_start_s) +
                " is after the end of the run (duration_s = " + Number(duration) + ")");
  const bool paired =
      std::find(schema.pairs.begin(), schema.pairs.end(),
                std::make_pair(s.plant.type, s.workpiece.type)) != schema.pairs.end();
  if (!paired)
    cx.Fail("/workpiece/type", "plant \"" + s.plant.type + "\" cannot press on workpiece \"" +
                                   s.workpiece.type + "\"");
  CheckSection(cx, *FindType(schema.plants, s.plant.type), s.plant.config, sx, "/plant");
  CheckSection(cx, *FindType(schema.workpieces, s.workpiece.type), s.workpiece.config, sx,
               "/workpiece");
  return s;
}

// Merges patch into base. An object that names a "type" replaces the base object whole, since
// its type decides which keys are allowed. The pointers (below prefix) whose values the patch
// set are appended to *replaced.
void MergeInto(json& base, const json& patch, const std::string& prefix,
               std::vector<std::string>* replaced) {
  for (auto it = patch.begin(); it != patch.end(); ++it) {
    const std::string p = prefix + "/" + PointerToken(it.key());
    json& slot = base[it.key()];
    if (slot.is_object() && it->is_object() && !it->contains("type")) {
      MergeInto(slot, *it, p, replaced);
    } else {
      slot = *it;
      replaced->push_back(p);
    }
  }
}

// The reference tokens of a pointer that json_pointer accepted ("/a~1b/0" -> "a/b", "0").
std::vector<std::string> PointerTokens(const std::string& pointer) {
  std::vector<std::string> tokens;
  for (std::size_t pos = 0; pos < pointer.size();) {
    const std::size_t next = std::min(pointer.find('/', pos + 1), pointer.size());
    std::string t;
    for (std::size_t i = pos + 1; i < next; ++i) {
      if (pointer[i] == '~' && i + 1 < next) {
        t += pointer[i + 1] == '1' ? '/' : '~';
        ++i;
      } else {
        t += pointer[i];
      }
    }
    tokens.push_back(std::move(t));
    pos = next;
  }
  return tokens;
}

// Sets the value at o.pointer, creating missing objects on the way (validation then checks
// every key). An array element is named by its index; the array's size appends.
void ApplyOverride(const Context& cx, json& doc, const Override& o) {
  const std::string name = OverrideName(o);
  try {
    (void)json::json_pointer(o.pointer);
  } catch (const json::exception&) {
    throw InputError(name + ": not a JSON pointer (expected /section/key)");
  }
  const std::vector<std::string> tokens = PointerTokens(o.pointer);
  if (tokens.empty()) throw InputError(name + ": the pointer must name a key, e.g. /task/force_N");
  json* node = &doc;
  std::string at;  // the pointer walked so far
  for (const std::string& t : tokens) {
    if (node->is_null()) *node = json::object();
    if (node->is_object()) {
      node = &(*node)[t];
    } else if (node->is_array()) {
      const std::size_t n = node->size();
      const bool digits =
          !t.empty() && t.size() <= 9 && (t == "0" || t[0] != '0') &&
          std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
      const std::size_t index = digits ? std::stoul(t) : n + 1;
      if (index > n)
        throw InputError(name + ": " + at + " is an array of " + std::to_string(n) + " in " +
                         cx.source() + "; expected an index from 0 to " + std::to_string(n) + " (" +
                         std::to_string(n) + " appends)");
      if (index == n) node->push_back(json());
      node = &(*node)[index];
    } else {
      throw InputError(name + ": " + at + " is not an object in " + cx.source());
    }
    at += "/" + PointerToken(t);
  }
  *node = o.value;
}

}  // namespace

Override ParseOverride(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || text[0] != '/')
    throw InputError("--set " + text + ": expected /json/pointer=VALUE");
  // Everything in a scenario is UTF-8 text; bytes that are not could not be echoed back.
  if (!IsValidUtf8(text))
    throw InputError("--set " + text + ": not valid UTF-8 (a scenario is UTF-8 text)");
  Override o;
  o.pointer = text.substr(0, eq);
  const std::string value = text.substr(eq + 1);
  // The value follows the file's rules (no duplicate keys, numbers a double can hold, bounded
  // nesting); text that is not JSON at all is a bare string.
  if (!TryParseStrictJson(value, "--set", &o.value, o.pointer)) o.value = value;
  return o;
}

namespace {

// Top-level keys, schema_version and name; returns the name.
std::string CheckHeader(const Context& cx, const json& doc) {
  ExpectObject(cx, doc, "");
  static const std::vector<std::string> kTop = {
      "schema_version", "name", "description", "seed",    "plant",   "workpiece", "physics",
      "control",        "task", "sensor",      "metrics", "outputs", "variants"};
  for (auto it = doc.begin(); it != doc.end(); ++it)
    if (std::find(kTop.begin(), kTop.end(), it.key()) == kTop.end())
      cx.Fail("/" + PointerToken(it.key()), UnknownKey(it.key(), kTop));
  if (!doc.contains("schema_version"))
    cx.Fail("/schema_version",
            "missing; this forcebench reads schema_version " + std::to_string(kSchemaVersion));
  if (!doc["schema_version"].is_number_integer() ||
      doc["schema_version"].get<long long>() != kSchemaVersion)
    cx.Fail("/schema_version", "got " + DescribeJson(doc["schema_version"]) +
                                   "; this forcebench reads schema_version " +
                                   std::to_string(kSchemaVersion));
  if (!doc.contains("name")) cx.Fail("/name", "missing; every scenario has a name");
  return ReadName(cx, doc["name"], "/name");
}

}  // namespace

std::vector<Scenario> LoadScenarioJson(const ScenarioSchema& schema, const json& file_doc,
                                       const std::string& source,
                                       const std::vector<Override>& overrides,
                                       const std::vector<std::string>& only) {
  Context cx(source, overrides);
  CheckHeader(cx, file_doc);

  // --set under /variants edits the file's list of variants before the merge, exactly as the
  // same value in the file would; every other --set applies to each run after the merge, so it
  // wins over a variant's own value.
  std::vector<Override> after_merge;
  json edited;
  const json* doc_ptr = &file_doc;
  for (const Override& o : overrides) {
    if (!IsVariantsPointer(o.pointer)) {
      after_merge.push_back(o);
      continue;
    }
    if (doc_ptr != &edited) edited = file_doc;
    doc_ptr = &edited;
    ApplyOverride(cx, edited, o);
  }
  const json& doc = *doc_ptr;
  const std::string name = CheckHeader(cx, doc);

  // Each variant is the base with the variant's sections merged in.
  struct Planned {
    std::string suffix;
    json doc;
    Context cx;
  };
  std::vector<Planned> docs;
  json base = doc;
  base.erase("variants");
  if (doc.contains("variants")) {
    const json& vars = doc["variants"];
    if (!vars.is_array() || vars.empty())
      cx.Fail("/variants", "expected a non-empty array of objects, got " + DescribeJson(vars));
    std::set<std::string> seen;
    for (size_t i = 0; i < vars.size(); ++i) {
      const std::string vptr = "/variants/" + std::to_string(i);
      const json& v = vars[i];
      ExpectObject(cx, v, vptr);
      if (!v.contains("name")) cx.Fail(vptr + "/name", "missing; every variant has a name");
      const std::string vname = ReadName(cx, v["name"], vptr + "/name");
      if (!seen.insert(vname).second)
        cx.Fail(vptr + "/name", "duplicate variant \"" + vname + "\"");
      json merged = base;
      std::vector<std::string> from_variant;
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (it.key() == "name") continue;
        const auto& keys = SectionKeys();
        if (it.key() != "description" && it.key() != "seed" &&
            std::find(keys.begin(), keys.end(), it.key()) == keys.end()) {
          std::vector<std::string> allowed = {"name", "description", "seed"};
          allowed.insert(allowed.end(), keys.begin(), keys.end());
          cx.Fail(vptr + "/" + PointerToken(it.key()),
                  "unknown key" + DidYouMean(it.key(), allowed) +
                      "; a variant may set name, description, seed and the sections");
        }
        json patch = json::object();
        patch[it.key()] = it.value();
        MergeInto(merged, patch, "", &from_variant);
      }
      docs.push_back({"-" + vname, std::move(merged), cx.ForVariant(i, std::move(from_variant))});
    }
  } else {
    docs.push_back({"", std::move(base), cx});
  }

  std::vector<Scenario> out;
  for (Planned& p : docs) {
    const std::string planned = name + p.suffix;
    if (!MatchesAny(planned, only)) continue;
    for (const Override& o : after_merge) ApplyOverride(p.cx, p.doc, o);
    // Overrides may touch the header too (/name, /seed, a key that does not exist): check again.
    out.push_back(Validate(p.cx, schema, p.doc, CheckHeader(p.cx, p.doc) + p.suffix));
  }
  return out;
}

std::vector<std::string> RunNamesOf(const json& doc) {
  if (!doc.is_object() || !doc.contains("name") || !doc["name"].is_string()) return {};
  const std::string name = doc["name"].get<std::string>();
  if (!doc.contains("variants") || !doc["variants"].is_array()) return {name};
  std::vector<std::string> names;
  for (const json& v : doc["variants"])
    if (v.is_object() && v.contains("name") && v["name"].is_string())
      names.push_back(name + "-" + v["name"].get<std::string>());
  return names;
}

std::vector<Scenario> LoadScenarioFile(const ScenarioSchema& schema, const std::string& path,
                                       const std::vector<Override>& overrides,
                                       const std::vector<std::string>& only) {
  return LoadScenarioJson(schema, LoadStrictJsonFile(path), path, overrides, only);
}

}  // namespace fb
