#include "gate/baseline.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/errors.h"
#include "core/patterns.h"
#include "core/text.h"
#include "gate/json_read.h"

namespace fb::gate {
namespace {

using nlohmann::json;

// Schema 2 records each run's inputs; schema 1 files are still read (check warns).
constexpr int kBaselineSchema = 2;
constexpr const char* kBaselineKind = "forcebench-baseline";

double NonNegative(const json& j, const std::string& src, const std::string& at) {
  if (!j.is_number() || !std::isfinite(j.get<double>()) || j.get<double>() < 0)
    throw InputErrorAt(src, at, "expected a number >= 0, got " + j.dump());
  return j.get<double>();
}

Direction ParseDirection(const json& j, const std::string& src, const std::string& at) {
  for (Direction d : {Direction::kTwoSided, Direction::kHigherIsWorse, Direction::kLowerIsWorse})
    if (j.is_string() && j.get<std::string>() == DirectionName(d)) return d;
  throw InputErrorAt(src, at,
                     "expected two_sided, higher_is_worse or lower_is_worse, got " + j.dump());
}

// Applies the fields of a tolerance object onto t.
Tolerance ApplyTolerance(Tolerance t, const json& j, const std::string& src,
                         const std::string& at) {
  if (!j.is_object())
    throw InputErrorAt(src, at, "expected {abs, rel, direction}, got " + j.dump());
  OnlyKeys(j, {"abs", "rel", "direction"}, src, at);
  if (j.contains("abs")) t.abs = NonNegative(j["abs"], src, at + "/abs");
  if (j.contains("rel")) t.rel = NonNegative(j["rel"], src, at + "/rel");
  if (j.contains("direction")) t.direction = ParseDirection(j["direction"], src, at + "/direction");
  return t;
}

json ToleranceJson(const Tolerance& t) {
  return json{{"abs", t.abs}, {"rel", t.rel}, {"direction", DirectionName(t.direction)}};
}

BaselineRow Row(const std::string& src, const std::string& run, const std::string& metric) {
  BaselineRow r;
  r.source = src;
  r.run = run;
  r.metric = metric;
  return r;
}

// The run's wall time; metrics schema 1 kept it in /context.
double WallTime(const json& doc) {
  for (const char* p : {"/timing/wall_time_s", "/context/wall_time_s"}) {
    const MetricValue v = Lookup(doc, p);
    if (v.kind == MetricValue::kNumber && v.number >= 0) return v.number;
  }
  return -1;
}

std::string Signed(double v) { return (v > 0 ? "+" : "") + NumberText(v, 4); }

BaselineRow CompareValue(const std::string& src, const std::string& run, const std::string& pointer,
                         const json& base, const MetricValue& cur, const Tolerance& tol) {
  BaselineRow r = Row(src, run, pointer);
  r.baseline = base.is_null()     ? "null"
               : base.is_string() ? base.get<std::string>()
                                  : NumberText(base.get<double>(), 6);
  r.current = ValueText(cur);
  if (cur.kind == MetricValue::kMissing) {
    r.verdict = Verdict::kFail;
    r.note = "metric missing from metrics.json";
    return r;
  }
  if (base.is_string() || cur.kind == MetricValue::kString) {
    const bool same =
        base.is_string() && cur.kind == MetricValue::kString && base.get<std::string>() == cur.text;
    r.verdict = same ? Verdict::kPass : Verdict::kFail;
    if (!same) r.note = "changed from " + r.baseline + " to " + r.current;
    return r;
  }
  if (base.is_null() || cur.kind == MetricValue::kNull) {
    const bool both = base.is_null() && cur.kind == MetricValue::kNull;
    r.verdict = both ? Verdict::kPass : Verdict::kFail;
    if (!both) r.note = base.is_null() ? "was null, now a number" : "became null";
    return r;
  }
  if (cur.kind != MetricValue::kNumber) {
    r.verdict = Verdict::kFail;
    r.note = "not a number: " + cur.text;
    return r;
  }
  const double b = base.get<double>(), c = cur.number, d = c - b;
  const double allowed = tol.abs + tol.rel * std::fabs(b);
  r.delta = Signed(d);
  r.delta_pct = b != 0 ? Signed(100.0 * d / std::fabs(b)) + " %" : "";
  r.allowed = (tol.direction == Direction::kHigherIsWorse  ? "+"
               : tol.direction == Direction::kLowerIsWorse ? "-"
                                                           : "±") +
              NumberText(allowed, 4);
  if (std::fabs(d) <= allowed) {
    r.verdict = Verdict::kPass;
    return r;
  }
  const bool better = (tol.direction == Direction::kHigherIsWorse && d < 0) ||
                      (tol.direction == Direction::kLowerIsWorse && d > 0);
  if (better) {
    r.verdict = Verdict::kImproved;
    r.note = "better than the baseline beyond tolerance; refresh it with baseline --update";
    return r;
  }
  r.verdict = Verdict::kFail;
  if (b == 0 && tol.abs == 0)
    r.note = "baseline 0 with only a relative tolerance: any change fails (give an abs tolerance)";
  else
    r.note = std::string(d > 0 ? "higher" : "lower") + " than the baseline by " +
             NumberText(std::fabs(d), 4) + ", allowed " + NumberText(allowed, 4);
  return r;
}

}  // namespace

const char* DirectionName(Direction d) {
  switch (d) {
    case Direction::kTwoSided:
      return "two_sided";
    case Direction::kHigherIsWorse:
      return "higher_is_worse";
    case Direction::kLowerIsWorse:
      return "lower_is_worse";
  }
  return "?";
}

Tolerance TolerancePolicy::For(const std::string& run, const std::string& pointer) const {
  const auto m = metrics.find(pointer);
  Tolerance t = m != metrics.end() ? m->second : fallback;
  const auto o = run_overrides.find(run);
  if (o != run_overrides.end() && o->second.contains(pointer)) {
    const json& j = o->second.at(pointer);
    if (j.contains("abs")) t.abs = j["abs"].get<double>();
    if (j.contains("rel")) t.rel = j["rel"].get<double>();
    if (j.contains("direction")) t.direction = ParseDirection(j["direction"], "", "");
  }
  return t;
}

Baseline ParseBaseline(const json& doc, const std::string& src) {
  if (!doc.is_object()) throw InputError(src + ": a baseline file is a JSON object");
  OnlyKeys(doc,
           {"schema_version", "kind", "description", "made_from", "metrics", "tolerances", "runs"},
           src, "");
  if (!doc.contains("schema_version") || !doc["schema_version"].is_number_integer() ||
      doc["schema_version"] < 1 || doc["schema_version"] > kBaselineSchema)
    throw InputErrorAt(
        src, "/schema_version",
        "expected baseline schema_version 1 or " + std::to_string(kBaselineSchema) + ", got " +
            (doc.contains("schema_version") ? doc["schema_version"].dump() : std::string("none")));
  if (!doc.contains("kind") || doc["kind"] != kBaselineKind)
    throw InputErrorAt(src, "/kind", std::string("expected \"") + kBaselineKind + "\"");
  Baseline b;
  b.source = src;
  b.schema_version = doc["schema_version"].get<int>();
  if (doc.contains("description")) {
    if (!doc["description"].is_string())
      throw InputErrorAt(src, "/description", "expected a string");
    b.description = doc["description"].get<std::string>();
  }
  if (doc.contains("made_from") && !doc["made_from"].is_object())
    throw InputErrorAt(src, "/made_from", "expected an object");
  if (!doc.contains("metrics") || !doc["metrics"].is_array())
    throw InputErrorAt(src, "/metrics", "expected the list of JSON pointers the baseline records");
  for (size_t i = 0; i < doc["metrics"].size(); ++i) {
    const json& p = doc["metrics"][i];
    const std::string at = "/metrics/" + std::to_string(i);
    if (!p.is_string()) throw InputErrorAt(src, at, "expected a JSON pointer, got " + p.dump());
    CheckGatedPointer(p.get<std::string>(), src, at);
    b.pointers.push_back(p.get<std::string>());
  }

  const json& tol = Object(doc, "tolerances", src, "");
  OnlyKeys(tol, {"default", "metrics", "runs"}, src, "/tolerances");
  if (tol.contains("default"))
    b.tolerances.fallback = ApplyTolerance({}, tol["default"], src, "/tolerances/default");
  if (tol.contains("metrics")) {
    const json& m = Object(tol, "metrics", src, "/tolerances");
    for (const auto& [ptr, t] : m.items()) {
      const std::string at = "/tolerances/metrics/" + PointerToken(ptr);
      CheckGatedPointer(ptr, src, at);
      b.tolerances.metrics[ptr] = ApplyTolerance(b.tolerances.fallback, t, src, at);
    }
  }
  if (tol.contains("runs")) {
    const json& r = Object(tol, "runs", src, "/tolerances");
    for (const auto& [run, per] : r.items()) {
      const std::string at = "/tolerances/runs/" + PointerToken(run);
      if (!per.is_object()) throw InputErrorAt(src, at, "expected {pointer: tolerance}");
      for (const auto& [ptr, t] : per.items()) {
        CheckGatedPointer(ptr, src, at + "/" + PointerToken(ptr));
        ApplyTolerance({}, t, src, at + "/" + PointerToken(ptr));  // checks it
      }
      b.tolerances.run_overrides[run] = per;
    }
  }

  const json& runs = Object(doc, "runs", src, "");
  for (const auto& [name, rj] : runs.items()) {
    const std::string at = "/runs/" + PointerToken(name);
    if (!rj.is_object()) throw InputErrorAt(src, at, "expected {outcome, inputs, metrics}");
    if (b.schema_version == 1)
      OnlyKeys(rj, {"outcome", "metrics"}, src, at);
    else
      OnlyKeys(rj, {"outcome", "inputs", "metrics"}, src, at);
    BaselineRun br;
    if (rj.contains("inputs")) {
      CheckInputs(rj["inputs"], src, at + "/inputs");
      br.inputs = rj["inputs"];
    }
    if (!rj.contains("outcome") || !rj["outcome"].is_string())
      throw InputErrorAt(src, at + "/outcome", "expected completed, diverged or invalid_output");
    br.outcome = rj["outcome"].get<std::string>();
    if (br.outcome != "completed" && br.outcome != "diverged" && br.outcome != "invalid_output")
      throw InputErrorAt(src, at + "/outcome",
                         "expected completed, diverged or invalid_output, got " + br.outcome);
    const json& m = Object(rj, "metrics", src, at);
    for (const auto& [ptr, v] : m.items()) {
      const std::string vat = at + "/metrics/" + PointerToken(ptr);
      CheckGatedPointer(ptr, src, vat);
      if (std::find(b.pointers.begin(), b.pointers.end(), ptr) == b.pointers.end())
        throw InputErrorAt(src, vat, "is not in the baseline's /metrics list");
      if (!v.is_number() && !v.is_string() && !v.is_null())
        throw InputErrorAt(src, vat, "expected a number, a string or null, got " + v.dump());
      br.metrics[ptr] = v;
    }
    b.runs[name] = br;
  }
  for (const auto& [run, per] : b.tolerances.run_overrides)
    if (!b.runs.count(run))
      throw InputErrorAt(src, "/tolerances/runs/" + PointerToken(run),
                         "names a run the baseline lacks");
  return b;
}

std::string InputsWarning(const Baseline& b) {
  std::vector<std::string> without;
  for (const auto& [name, r] : b.runs)
    if (r.inputs.is_null()) without.push_back(name);
  if (without.empty()) return "";
  const std::string refresh =
      ": a run made from another scenario, model or controller passes on matching numbers; "
      "refresh it with forcebench baseline RESULTS -o " +
      b.source + " --update";
  if (b.schema_version == 1)
    return b.source + ": made before baselines recorded what produced each run (schema_version 1)" +
           refresh;
  return b.source + ": " + std::to_string(without.size()) + " of " + std::to_string(b.runs.size()) +
         " runs record no inputs (" + OneLine(without.front(), 60) +
         (without.size() > 1 ? ", ..." : "") + ")" + refresh;
}

std::vector<std::string> DefaultBaselineMetrics() {
  std::vector<std::string> out;
  for (const char* f : {"force_true", "force_measured"})
    for (const char* m : {"contact/overshoot_pct", "contact/peak_force_N", "tracking/rmse_N",
                          "tracking/max_abs_err_N"})
      out.push_back(std::string("/") + f + "/" + m);
  for (const char* w : {"approach", "contact", "tracking"})
    out.push_back(std::string("/telemetry/sigma/") + w + "/mean");
  out.push_back("/stability/verdict");      // metrics schema 2
  out.push_back("/mujoco_warnings/count");  // metrics schema 2
  return out;
}

json DefaultTolerancesJson() {
  json t;
  t["default"] = ToleranceJson({0.0, 0.02, Direction::kTwoSided});
  json m;
  for (const char* f : {"force_true", "force_measured"}) {
    const std::string p = std::string("/") + f;
    m[p + "/contact/overshoot_pct"] = ToleranceJson({0.5, 0.0, Direction::kHigherIsWorse});
    m[p + "/contact/peak_force_N"] = ToleranceJson({0.005, 0.005, Direction::kHigherIsWorse});
    m[p + "/tracking/rmse_N"] = ToleranceJson({0.001, 0.03, Direction::kHigherIsWorse});
    m[p + "/tracking/max_abs_err_N"] = ToleranceJson({0.002, 0.05, Direction::kHigherIsWorse});
  }
  for (const char* w : {"approach", "contact", "tracking"})
    m[std::string("/telemetry/sigma/") + w + "/mean"] =
        ToleranceJson({1e-5, 0.02, Direction::kTwoSided});
  m["/mujoco_warnings/count"] = ToleranceJson({0.0, 0.0, Direction::kHigherIsWorse});
  t["metrics"] = m;
  t["runs"] = json::object();
  return t;
}

std::string DefaultBaselineDescription() {
  return "Tolerances (a value passes when |current - baseline| <= abs + rel*|baseline|): the "
         "same scenario, seed and binary give identical metrics, so the tolerances only absorb "
         "what another compiler, CPU or MuJoCo build changes, and stay below what a controller "
         "change moves. Halving the physics timestep moves the suites' overshoot by at most 0.44 "
         "percentage points and their tracking RMSE by 2.2 %: overshoot may grow by 0.5 points, "
         "the peak force by 0.5 % + 5 mN, the tracking RMSE by 3 % + 1 mN, the maximum tracking "
         "error by 5 % + 2 mN (the peak of one tick, noisier than an RMSE), for the true and the "
         "measured force; these are higher_is_worse, so an improvement passes and asks for a "
         "refresh (baseline --update). The mean sigma per window is two-sided, 2 % + 1e-5: it is "
         "the controller's own state, a change either way is a different controller. The "
         "outcome and the stability verdict must not change, and the MuJoCo warning count must "
         "not grow.";
}

json MakeBaseline(const RunSet& runs, const InputSet& inputs,
                  const std::vector<std::string>& pointers, const json& tolerances,
                  const std::string& description) {
  json doc;
  doc["schema_version"] = kBaselineSchema;
  doc["kind"] = kBaselineKind;
  doc["description"] = description;
  json made = json::object();
  if (!runs.empty()) {
    const json& first = runs.begin()->second;
    made["metrics_schema_version"] = first.value("schema_version", 0);
    if (first.contains("context"))
      for (const char* k :
           {"forcebench_version", "git_revision", "mujoco_version", "build_type", "compiler"})
        if (first["context"].contains(k)) made[k] = first["context"][k];
  }
  doc["made_from"] = made;
  doc["metrics"] = pointers;
  doc["tolerances"] = tolerances;
  json rj = json::object();
  for (const auto& [name, m] : runs) {
    json r;
    r["outcome"] = m.contains("outcome") && m["outcome"].contains("status")
                       ? m["outcome"]["status"]
                       : json("invalid_output");
    const auto in = inputs.find(name);
    if (in != inputs.end()) r["inputs"] = in->second;
    json vals = json::object();
    for (const std::string& p : pointers) {
      // As written in metrics.json: a count stays an integer.
      const MetricValue v = Lookup(m, p);
      if (v.kind == MetricValue::kNumber || v.kind == MetricValue::kNull ||
          v.kind == MetricValue::kString)
        vals[p] = m.at(json::json_pointer(p));
    }
    r["metrics"] = vals;
    rj[name] = r;
  }
  doc["runs"] = rj;
  return doc;
}

std::vector<std::string> DiffBaselines(const Baseline& before, const Baseline& after) {
  std::vector<std::string> out;
  for (const auto& [name, r] : before.runs)
    if (!after.runs.count(name)) out.push_back(name + ": removed");
  for (const auto& [name, r] : after.runs) {
    const auto old = before.runs.find(name);
    if (old == before.runs.end()) {
      out.push_back(name + ": added");
      continue;
    }
    if (old->second.inputs.is_null() && !r.inputs.is_null())
      out.push_back(name + ": inputs recorded (none before)");
    else if (!r.inputs.is_null())
      for (const std::string& line : DiffInputs(old->second.inputs, r.inputs))
        out.push_back(name + " input " + line);
    if (old->second.outcome != r.outcome)
      out.push_back(name + " /outcome/status: " + old->second.outcome + " -> " + r.outcome);
    for (const auto& [ptr, v] : r.metrics) {
      const auto o = old->second.metrics.find(ptr);
      if (o == old->second.metrics.end())
        out.push_back(name + " " + ptr + ": added " + v.dump());
      else if (o->second != v)
        out.push_back(name + " " + ptr + ": " + o->second.dump() + " -> " + v.dump());
    }
    for (const auto& [ptr, v] : old->second.metrics)
      if (!r.metrics.count(ptr)) out.push_back(name + " " + ptr + ": removed");
  }
  return out;
}

std::vector<BaselineRow> CompareToBaseline(const Baseline& b, const RunSet& runs,
                                           const InputSet& inputs,
                                           const std::vector<std::string>& only) {
  std::vector<BaselineRow> rows;
  for (const auto& [name, br] : b.runs) {
    if (!MatchesAny(name, only)) continue;
    const auto it = runs.find(name);
    if (it == runs.end()) {
      BaselineRow r = Row(b.source, name, "(run)");
      r.baseline = br.outcome;
      r.current = "missing";
      r.verdict = Verdict::kFail;
      r.note = "run missing from the results";
      rows.push_back(r);
      continue;
    }
    const json& doc = it->second;
    const double time_s = WallTime(doc);
    const size_t first = rows.size();
    if (!br.inputs.is_null()) {
      const auto in = inputs.find(name);
      const std::vector<std::string> changes =
          DiffInputs(br.inputs, in != inputs.end() ? in->second : json::object());
      if (!changes.empty()) {
        BaselineRow c = Row(b.source, name, "(inputs)");
        c.baseline = "recorded";
        c.current = changes.size() == 1 ? "1 change" : std::to_string(changes.size()) + " changes";
        c.verdict = Verdict::kInputChanged;
        c.note = "made from other inputs: ";
        for (size_t i = 0; i < changes.size(); ++i) c.note += (i ? "; " : "") + changes[i];
        rows.push_back(c);
      }
    }
    BaselineRow o = Row(b.source, name, "/outcome/status");
    o.baseline = br.outcome;
    const MetricValue status = Lookup(doc, "/outcome/status");
    o.current = ValueText(status);
    const bool same = status.kind == MetricValue::kString && status.text == br.outcome;
    o.verdict = same ? Verdict::kPass : Verdict::kFail;
    if (!same) {
      o.note = "outcome changed from " + br.outcome + " to " + o.current;
      const MetricValue reason = Lookup(doc, "/outcome/reason");
      if (reason.kind == MetricValue::kString && !reason.text.empty()) o.note += ": " + reason.text;
    }
    rows.push_back(o);
    for (const auto& [ptr, v] : br.metrics)
      rows.push_back(
          CompareValue(b.source, name, ptr, v, Lookup(doc, ptr), b.tolerances.For(name, ptr)));
    for (size_t i = first; i < rows.size(); ++i) rows[i].time_s = time_s;
  }
  return rows;
}

std::vector<BaselineRow> NewRuns(const std::vector<Baseline>& baselines, const RunSet& runs,
                                 const std::vector<std::string>& only) {
  std::vector<BaselineRow> rows;
  for (const auto& [name, doc] : runs) {
    if (!MatchesAny(name, only)) continue;
    bool known = false;
    for (const Baseline& b : baselines) known = known || b.runs.count(name) > 0;
    if (known) continue;
    BaselineRow r = Row(baselines.empty() ? "" : baselines.front().source, name, "(run)");
    r.baseline = "missing";
    r.current = ValueText(Lookup(doc, "/outcome/status"));
    r.verdict = Verdict::kNew;
    r.note = "new run, not in the baseline";
    r.time_s = WallTime(doc);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace fb::gate
