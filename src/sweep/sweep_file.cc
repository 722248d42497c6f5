#include "sweep/sweep_file.h"

#include <algorithm>
#include <limits>
#include <set>

#include "scenario/json_strict.h"
#include "scenario/key_table.h"

namespace fb {
namespace {

using json = nlohmann::json;

// Bounds of the file's whole numbers: counts fit an int, seeds a long long.
constexpr long long kMaxCount = std::numeric_limits<int>::max();
constexpr long long kMaxSeed = std::numeric_limits<long long>::max();
constexpr std::size_t kMaxNameLength = 100;

// Every key a sweep file may hold (scenario/key_table.h).
const std::vector<KeyDoc>& Keys() {
  static const std::vector<KeyDoc> keys = {
      {"", "schema_version", "integer", "", "must be 1"},
      {"", "name", "string", "",
       "sweep name: letters, digits, `.`, `_`, `-`; the results go to `OUT/<name>/`"},
      {"", "description", "string", "\"\"", "free text"},
      {"", "base", "list of objects", "",
       "the base runs; every task is one base run with one point of the axes"},
      {"", "set", "object", "{}",
       "fixed overrides, JSON pointer → value, applied to every base run before the axes "
       "(the same rules as `--set`)"},
      {"", "axes", "list of objects", "[]", "the swept keys (below); none = the base runs only"},
      {"", "combine", "\"grid\" \\| \"zip\" \\| \"random\"", "\"grid\"",
       "grid: cartesian product of the axes' points; zip: the i-th point of every axis (equal "
       "lengths); random: `samples` independent draws of every axis"},
      {"", "samples", "integer ≥ 1", "—", "number of points in random mode (required there)"},
      {"", "replicates", "integer ≥ 1", "1",
       "independent repetitions of every point; replicate r runs with seed = base seed + r"},
      {"", "metrics", "list of objects", "[]",
       "summary columns: `name` and `pointer` into metrics.json (a missing value is empty)"},
      {"", "objectives", "list of objects", "[]",
       "Pareto objectives: `metric` (a metrics name) and `goal` (\"min\" or \"max\")"},
      {"", "stability", "object", "{}", "how a task is classified stable (below)"},
      {"", "expected_outcomes", "list of \"diverged\" \\| \"invalid_output\"", "[]",
       "outcomes that are this sweep's results rather than failures (a stability map whose "
       "unstable points diverge): the sweep exits 0 when every task completed or ended in one "
       "of them; the summary counts them as any other outcome"},
      {"base[]", "file", "string", "—",
       "a scenario file, relative to the sweep file's folder (or `scenario`)"},
      {"base[]", "only", "list of strings", "[]", "run-name patterns within the file"},
      {"base[]", "scenario", "object", "—", "an inline scenario instead of `file`"},
      {"axes[]", "pointer", "string", "", "JSON pointer of the scenario key this axis sets"},
      {"axes[]", "name", "string", "last pointer token", "label in task names and summary columns"},
      {"axes[]", "values", "list", "—", "explicit points (exactly one of values, range, sample)"},
      {"axes[]", "range", "object", "—", "evenly spaced points: from, to, steps, scale"},
      {"axes[]", "sample", "object", "—", "random points: dist and its parameters, seed, count"},
      {"axes[]", "integer", "bool", "false", "round every point to a whole number"},
      {"range", "from", "number", "", "first point"},
      {"range", "to", "number", "", "last point"},
      {"range", "steps", "integer ≥ 1", "", "number of points, ends included"},
      {"range", "scale", "\"linear\" \\| \"log\"", "\"linear\"",
       "log: geometric spacing (from and to > 0)"},
      {"sample", "dist", "\"uniform\" \\| \"log_uniform\" \\| \"normal\" \\| \"choice\"", "",
       "the distribution"},
      {"sample", "low", "number", "—", "uniform, log_uniform (> 0): lower end"},
      {"sample", "high", "number", "—", "uniform, log_uniform: upper end"},
      {"sample", "mean", "number", "—", "normal: mean"},
      {"sample", "std", "number ≥ 0", "—", "normal: standard deviation"},
      {"sample", "clip", "[low, high]", "none", "normal: draws are clipped into this interval"},
      {"sample", "values", "list", "—", "choice: the points drawn from, with equal weight"},
      {"sample", "seed", "integer ≥ 0", "1",
       "this axis's own random stream (SplitMix64); the same seed gives the same draws"},
      {"sample", "count", "integer ≥ 1", "—", "draws in grid and zip mode (random mode: samples)"},
      {"metrics[]", "name", "string", "", "column name"},
      {"metrics[]", "pointer", "string", "", "JSON pointer into metrics.json"},
      {"objectives[]", "metric", "string", "", "a name from `metrics`"},
      {"objectives[]", "goal", "\"min\" \\| \"max\"", "\"min\"", "direction"},
      {"stability", "max_abs_err_N", "number > 0", "5",
       "built-in rule: stable = outcome completed and tracking max \\|f_true − f_d\\| ≤ this "
       "(and, when given, at most `max_contact_losses` contact losses after first contact)"},
      {"stability", "max_contact_losses", "integer ≥ 0", "not checked", "built-in rule (above)"},
      {"stability", "pointer", "string", "none",
       "instead of the built-in rule: a verdict in metrics.json, e.g. `/stability/verdict`"},
      {"stability", "stable_values", "list of strings", "[\"settled\"]",
       "with `pointer`: the verdicts that count as stable"},
  };
  return keys;
}

void LoadSample(const KeyTableReader& cx, const json& s, const std::string& ptr, Axis& a) {
  cx.CheckKeys(s, "sample", ptr);
  if (!s.contains("dist")) cx.Fail(ptr + "/dist", "required key is missing");
  const std::string d = cx.String(s["dist"], ptr + "/dist");
  auto need = [&](const char* k) -> const json& {
    if (!s.contains(k)) cx.Fail(ptr + "/" + k, std::string("required for dist \"") + d + "\"");
    return s[k];
  };
  auto forbid = [&](std::initializer_list<const char*> ks) {
    for (const char* k : ks)
      if (s.contains(k)) cx.Fail(ptr + "/" + k, "not used by dist \"" + d + "\"");
  };
  if (d == "uniform" || d == "log_uniform") {
    a.dist = d == "uniform" ? Distribution::kUniform : Distribution::kLogUniform;
    a.low = cx.Number(need("low"), ptr + "/low");
    a.high = cx.Number(need("high"), ptr + "/high");
    forbid({"mean", "std", "clip", "values"});
    if (!(a.low < a.high)) cx.Fail(ptr + "/high", "must be greater than low");
    if (d == "log_uniform" && a.low <= 0) cx.Fail(ptr + "/low", "must be > 0 for log_uniform");
  } else if (d == "normal") {
    a.dist = Distribution::kNormal;
    a.mean = cx.Number(need("mean"), ptr + "/mean");
    a.std = cx.Number(need("std"), ptr + "/std");
    forbid({"low", "high", "values"});
    if (a.std < 0) cx.Fail(ptr + "/std", "must be >= 0");
    if (s.contains("clip")) {
      const json& c = cx.List(s["clip"], ptr + "/clip");
      if (c.size() != 2) cx.Fail(ptr + "/clip", "expected [low, high]");
      a.clip = true;
      a.clip_low = cx.Number(c[0], ptr + "/clip/0");
      a.clip_high = cx.Number(c[1], ptr + "/clip/1");
      if (!(a.clip_low <= a.clip_high)) cx.Fail(ptr + "/clip", "low must not exceed high");
    }
  } else if (d == "choice") {
    a.dist = Distribution::kChoice;
    forbid({"low", "high", "mean", "std", "clip"});
    const json& v = cx.List(need("values"), ptr + "/values");
    if (v.empty()) cx.Fail(ptr + "/values", "needs at least one value");
    a.values.assign(v.begin(), v.end());
  } else {
    cx.Fail(ptr + "/dist", "\"" + d + "\" is not one of: uniform, log_uniform, normal, choice");
  }
  if (s.contains("seed")) a.seed = cx.Integer(s["seed"], ptr + "/seed", 0, kMaxSeed);
  if (s.contains("count")) a.count = cx.Integer(s["count"], ptr + "/count", 1, kMaxCount);
}

Axis LoadAxis(const KeyTableReader& cx, const json& j, const std::string& ptr) {
  cx.CheckKeys(j, "axes[]", ptr);
  Axis a;
  if (!j.contains("pointer")) cx.Fail(ptr + "/pointer", "required key is missing");
  a.pointer = cx.Pointer(j["pointer"], ptr + "/pointer");
  a.name = j.contains("name") ? cx.String(j["name"], ptr + "/name")
                              : a.pointer.substr(a.pointer.rfind('/') + 1);
  if (!IsPlainName(a.name, kMaxNameLength))
    cx.Fail(ptr + "/name", "\"" + a.name + "\" must be 1-100 letters, digits, '.', '_' or '-'");
  if (j.contains("integer")) {
    a.integer = cx.Bool(j["integer"], ptr + "/integer");
  }
  const int kinds = j.contains("values") + j.contains("range") + j.contains("sample");
  if (kinds != 1) cx.Fail(ptr, "needs exactly one of values, range, sample");
  if (j.contains("values")) {
    a.kind = AxisKind::kValues;
    const json& v = cx.List(j["values"], ptr + "/values");
    if (v.empty()) cx.Fail(ptr + "/values", "needs at least one value");
    a.values.assign(v.begin(), v.end());
  } else if (j.contains("range")) {
    a.kind = AxisKind::kRange;
    const json& r = j["range"];
    const std::string rp = ptr + "/range";
    cx.CheckKeys(r, "range", rp);
    a.from = cx.Number(r["from"], rp + "/from");
    a.to = cx.Number(r["to"], rp + "/to");
    a.steps = cx.Integer(r["steps"], rp + "/steps", 1, kMaxCount);
    const std::string scale = r.contains("scale") ? cx.String(r["scale"], rp + "/scale") : "linear";
    if (scale != "linear" && scale != "log")
      cx.Fail(rp + "/scale", "\"" + scale + "\" is not one of: linear, log");
    a.log = scale == "log";
    if (a.log && (a.from <= 0 || a.to <= 0)) cx.Fail(rp, "a log range needs from > 0 and to > 0");
  } else {
    a.kind = AxisKind::kSample;
    LoadSample(cx, j["sample"], ptr + "/sample", a);
  }
  return a;
}

}  // namespace

SweepSpec LoadSweepJson(const json& doc, const std::string& source) {
  const KeyTableReader cx(source, Keys());
  cx.CheckKeys(doc, "", "");
  SweepSpec s;
  s.source = source;
  s.doc = nlohmann::ordered_json::parse(doc.dump());
  if (cx.Integer(doc["schema_version"], "/schema_version", 0, 1000) != kSweepSchemaVersion)
    cx.Fail("/schema_version", "expected 1, got " + doc["schema_version"].dump());
  s.name = cx.String(doc["name"], "/name");
  if (!IsPlainName(s.name, kMaxNameLength))
    cx.Fail("/name", "\"" + s.name + "\" must be 1-100 letters, digits, '.', '_' or '-'");
  if (doc.contains("description")) s.description = cx.String(doc["description"], "/description");

  const json& bases = cx.List(doc["base"], "/base");
  if (bases.empty()) cx.Fail("/base", "needs at least one base scenario");
  for (size_t i = 0; i < bases.size(); ++i) {
    const std::string bp = "/base/" + std::to_string(i);
    cx.CheckKeys(bases[i], "base[]", bp);
    SweepBase b;
    if (bases[i].contains("file") == bases[i].contains("scenario"))
      cx.Fail(bp, "needs exactly one of file, scenario");
    if (bases[i].contains("file")) {
      b.file = cx.ExistingFile(bases[i]["file"], bp + "/file");
    } else {
      if (!bases[i]["scenario"].is_object()) cx.Fail(bp + "/scenario", "expected an object");
      b.inline_scenario = bases[i]["scenario"];
    }
    if (bases[i].contains("only")) b.only = cx.Strings(bases[i]["only"], bp + "/only");
    s.bases.push_back(std::move(b));
  }
  if (doc.contains("set")) s.set = cx.Overrides(doc["set"], "/set");
  std::set<std::string> axis_names;
  if (doc.contains("axes")) {
    const json& axes = cx.List(doc["axes"], "/axes");
    for (size_t i = 0; i < axes.size(); ++i) {
      Axis a = LoadAxis(cx, axes[i], "/axes/" + std::to_string(i));
      if (!axis_names.insert(a.name).second)
        cx.Fail("/axes/" + std::to_string(i) + "/name", "axis name \"" + a.name + "\" repeats");
      s.axes.push_back(std::move(a));
    }
  }
  const std::string combine =
      doc.contains("combine") ? cx.String(doc["combine"], "/combine") : "grid";
  if (combine == "grid") {
    s.combine = Combine::kGrid;
  } else if (combine == "zip") {
    s.combine = Combine::kZip;
  } else if (combine == "random") {
    s.combine = Combine::kRandom;
  } else {
    cx.Fail("/combine", "\"" + combine + "\" is not one of: grid, zip, random");
  }
  if (s.combine == Combine::kRandom) {
    if (!doc.contains("samples")) cx.Fail("/samples", "required when combine is \"random\"");
    s.samples = cx.Integer(doc["samples"], "/samples", 1, kMaxCount);
  } else if (doc.contains("samples")) {
    cx.Fail("/samples", "only used when combine is \"random\"");
  }
  for (size_t i = 0; i < s.axes.size(); ++i) {
    const Axis& a = s.axes[i];
    const std::string ap = "/axes/" + std::to_string(i) + "/sample";
    if (a.kind != AxisKind::kSample) continue;
    if (s.combine == Combine::kRandom && a.count != 0)
      cx.Fail(ap + "/count", "not used in random mode (samples sets the number of draws)");
    if (s.combine != Combine::kRandom && a.count == 0)
      cx.Fail(ap + "/count", "required in grid and zip mode");
  }
  if (doc.contains("replicates"))
    s.replicates = cx.Integer(doc["replicates"], "/replicates", 1, kMaxCount);

  std::set<std::string> metric_names;
  if (doc.contains("metrics")) {
    const json& ms = cx.List(doc["metrics"], "/metrics");
    for (size_t i = 0; i < ms.size(); ++i) {
      const std::string mp = "/metrics/" + std::to_string(i);
      cx.CheckKeys(ms[i], "metrics[]", mp);
      SweepMetric m{cx.String(ms[i]["name"], mp + "/name"),
                    cx.Pointer(ms[i]["pointer"], mp + "/pointer")};
      if (!IsPlainName(m.name, kMaxNameLength))
        cx.Fail(mp + "/name", "\"" + m.name + "\" must be 1-100 letters, digits, '.', '_' or '-'");
      if (!metric_names.insert(m.name).second || axis_names.count(m.name))
        cx.Fail(mp + "/name", "column name \"" + m.name + "\" repeats");
      s.metrics.push_back(std::move(m));
    }
  }
  if (doc.contains("objectives")) {
    const json& os = cx.List(doc["objectives"], "/objectives");
    for (size_t i = 0; i < os.size(); ++i) {
      const std::string op = "/objectives/" + std::to_string(i);
      cx.CheckKeys(os[i], "objectives[]", op);
      Objective o;
      o.metric = cx.String(os[i]["metric"], op + "/metric");
      if (!metric_names.count(o.metric))
        cx.Fail(op + "/metric", "\"" + o.metric + "\" is not a name in /metrics");
      const std::string goal =
          os[i].contains("goal") ? cx.String(os[i]["goal"], op + "/goal") : "min";
      if (goal != "min" && goal != "max")
        cx.Fail(op + "/goal", "\"" + goal + "\" is not one of: min, max");
      o.minimise = goal == "min";
      s.objectives.push_back(o);
    }
  }
  s.stability.stable_values = {"settled"};
  if (doc.contains("stability")) {
    const json& st = doc["stability"];
    cx.CheckKeys(st, "stability", "/stability");
    if (st.contains("pointer")) {
      s.stability.pointer = cx.Pointer(st["pointer"], "/stability/pointer");
      if (st.contains("max_abs_err_N") || st.contains("max_contact_losses"))
        cx.Fail("/stability/pointer", "use either pointer or the built-in criterion's keys");
      if (st.contains("stable_values")) {
        s.stability.stable_values.clear();
        for (const json& v : cx.List(st["stable_values"], "/stability/stable_values"))
          s.stability.stable_values.push_back(cx.String(v, "/stability/stable_values"));
      }
    } else {
      if (st.contains("stable_values"))
        cx.Fail("/stability/stable_values", "only used with /stability/pointer");
      if (st.contains("max_abs_err_N")) {
        s.stability.max_abs_err_N = cx.Number(st["max_abs_err_N"], "/stability/max_abs_err_N");
        if (s.stability.max_abs_err_N <= 0) cx.Fail("/stability/max_abs_err_N", "must be > 0");
      }
      if (st.contains("max_contact_losses"))
        s.stability.max_contact_losses =
            cx.Integer(st["max_contact_losses"], "/stability/max_contact_losses", 0, kMaxCount);
    }
  }
  if (doc.contains("expected_outcomes")) {
    const json& eo = cx.List(doc["expected_outcomes"], "/expected_outcomes");
    for (size_t i = 0; i < eo.size(); ++i) {
      const std::string p = "/expected_outcomes/" + std::to_string(i);
      const std::string o = cx.OneOf(eo[i], p, ExpectableOutcomes());
      if (IsExpectedOutcome(s, o)) cx.Fail(p, "\"" + o + "\" repeats");
      s.expected_outcomes.push_back(o);
    }
  }
  return s;
}

bool IsExpectedOutcome(const SweepSpec& spec, const std::string& outcome) {
  return std::find(spec.expected_outcomes.begin(), spec.expected_outcomes.end(), outcome) !=
         spec.expected_outcomes.end();
}

SweepSpec LoadSweepFile(const std::string& path) {
  return LoadSweepJson(LoadStrictJsonFile(path), path);
}

void PrintSweepReference(std::FILE* out) {
  std::fprintf(out,
               "# Sweep file reference\n\n"
               "<!-- generated by scripts/make_docs_reference.sh; do not edit -->\n\n"
               "Generated by `forcebench sweep --reference` from the key table the sweep loader\n"
               "checks against. Loading is as strict as for scenarios: an unknown or duplicate\n"
               "key, a wrong type or a missing required key is an error naming its JSON pointer.\n"
               "Whether every point fits its scenario key is checked when the sweep expands,\n"
               "before anything runs.\n\n");
  PrintKeyTables(out, Keys(),
                 {{"", "Top level"},
                  {"base[]", "`/base/N`"},
                  {"axes[]", "`/axes/N`"},
                  {"range", "`/axes/N/range`"},
                  {"sample", "`/axes/N/sample`"},
                  {"metrics[]", "`/metrics/N`"},
                  {"objectives[]", "`/objectives/N`"},
                  {"stability", "`/stability`"}});
}

}  // namespace fb
