#include "tune/tune_file.h"

#include <set>

#include "scenario/json_strict.h"
#include "scenario/key_table.h"

namespace fb {
namespace {

using json = nlohmann::json;

// Every key a tune file may hold (scenario/key_table.h).
const std::vector<KeyDoc>& Keys() {
  static const std::vector<KeyDoc> keys = {
      {"", "schema_version", "integer", "", "must be 1"},
      {"", "name", "string", "",
       "tuning name: letters, digits, `.`, `_`, `-`; the results go to `OUT/<name>/`"},
      {"", "description", "string", "\"\"", "free text (copied into the preset's derivation)"},
      {"", "mode", "\"recip\" \\| \"exp\"", "",
       "the DAHI mode tuned; every training and validation run must be a `dahi` controller of "
       "this mode"},
      {"", "training", "list of objects", "", "the runs the objective is computed over"},
      {"", "validation", "list of objects", "[]",
       "runs evaluated at the start and at the result only, never seen by the optimiser"},
      {"", "set", "object", "{}",
       "fixed overrides, JSON pointer → value, applied to every training and validation run "
       "(e.g. a shorter `/task/duration_s`)"},
      {"", "parameters", "list of objects", "", "the tuned controller keys (below), 1 to 4"},
      {"", "objective", "object", "", "what is minimised (below)"},
      {"", "algorithm", "string", "\"LN_SBPLX\"",
       "NLopt algorithm, derivative-free: LN_SBPLX, LN_BOBYQA, LN_NELDERMEAD, LN_COBYLA, "
       "GN_DIRECT_L, GN_CRS2_LM, GN_ISRES"},
      {"", "max_evaluations", "integer ≥ 1", "40", "objective evaluations per start"},
      {"", "starts", "integer ≥ 1", "1",
       "independent optimisations run side by side, their candidates evaluated in one batch; "
       "start 0 begins at the parameters' `start`, the others at points drawn from `seed`"},
      {"", "seed", "integer ≥ 0", "1",
       "seeds NLopt's random numbers (GN_CRS2_LM, GN_ISRES) and the further starts"},
      {"", "xtol_rel", "number > 0", "0.001",
       "stop when a step changes every scaled parameter by less than this (relative)"},
      {"", "initial_step", "number in (0, 1]", "0.1",
       "local algorithms' first step, as a fraction of each parameter's (scaled) range"},
      {"", "keep_series", "bool", "false",
       "keep every evaluation run's series and plots (otherwise only metrics.json is kept)"},
      {"", "preset_name", "string", "`name`", "the name of the preset file written"},
      {"runs[]", "file", "string", "", "a scenario file, relative to the tune file's folder"},
      {"runs[]", "only", "list of strings", "[]", "run-name patterns within the file"},
      {"parameters[]", "name", "string", "",
       "a DAHI key: `alpha_per_N`, `beta_s_per_N`, `U` or `sigma_max`"},
      {"parameters[]", "low", "number", "", "lower bound (> 0 on a log scale)"},
      {"parameters[]", "high", "number", "", "upper bound (> low)"},
      {"parameters[]", "start", "number", "the first training run's value",
       "where start 0 begins; within [low, high]"},
      {"parameters[]", "scale", "\"log\" \\| \"linear\"", "\"log\"",
       "the scale the optimiser moves on; log suits gains spanning decades"},
      {"objective", "terms", "list of objects", "[]",
       "J = Σ weight × (metric over the training runs) + Σ limits + failures"},
      {"objective", "limits", "list of objects", "[]",
       "soft bounds: weight × mean over the runs of how far the metric lies beyond the bound"},
      {"objective", "failed_run_cost", "number ≥ 0", "1000",
       "added to J per run that did not complete or lacks a metric (then left out of the "
       "terms)"},
      {"terms[]", "metric", "string", "", "JSON pointer into metrics.json"},
      {"terms[]", "weight", "number", "1", "its weight (negative: maximised)"},
      {"terms[]", "reduce", "\"mean\" \\| \"max\"", "\"mean\"", "over the runs"},
      {"limits[]", "metric", "string", "", "JSON pointer into metrics.json"},
      {"limits[]", "max", "number", "—", "upper bound (exactly one of max, min)"},
      {"limits[]", "min", "number", "—", "lower bound"},
      {"limits[]", "weight", "number ≥ 0", "1", "penalty per unit beyond the bound"},
  };
  return keys;
}

std::vector<TuneRuns> LoadRuns(const KeyTableReader& cx, const json& j, const std::string& ptr) {
  std::vector<TuneRuns> out;
  const json& l = cx.List(j, ptr);
  for (size_t i = 0; i < l.size(); ++i) {
    const std::string rp = ptr + "/" + std::to_string(i);
    cx.CheckKeys(l[i], "runs[]", rp);
    TuneRuns r;
    r.file = cx.ExistingFile(l[i]["file"], rp + "/file");
    if (l[i].contains("only")) r.only = cx.Strings(l[i]["only"], rp + "/only");
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

const std::vector<std::string>& TuneAlgorithms() {
  static const std::vector<std::string> a = {"LN_SBPLX",  "LN_BOBYQA",   "LN_NELDERMEAD",
                                             "LN_COBYLA", "GN_DIRECT_L", "GN_CRS2_LM",
                                             "GN_ISRES"};
  return a;
}

TuneSpec LoadTuneJson(const json& doc, const std::string& source) {
  const KeyTableReader cx(source, Keys());
  cx.CheckKeys(doc, "", "");
  TuneSpec s;
  s.source = source;
  s.doc = nlohmann::ordered_json::parse(doc.dump());
  if (cx.Integer(doc["schema_version"], "/schema_version", 0, 1000) != kTuneSchemaVersion)
    cx.Fail("/schema_version", "expected 1, got " + doc["schema_version"].dump());
  s.name = cx.String(doc["name"], "/name");
  if (!IsPlainName(s.name, 100))
    cx.Fail("/name", "\"" + s.name + "\" must be 1-100 letters, digits, '.', '_' or '-'");
  if (doc.contains("description")) s.description = cx.String(doc["description"], "/description");
  s.mode = cx.OneOf(doc["mode"], "/mode", {"recip", "exp"});
  s.training = LoadRuns(cx, doc["training"], "/training");
  if (s.training.empty()) cx.Fail("/training", "needs at least one scenario file");
  if (doc.contains("validation")) s.validation = LoadRuns(cx, doc["validation"], "/validation");
  if (doc.contains("set")) s.set = cx.Overrides(doc["set"], "/set");

  const json& ps = cx.List(doc["parameters"], "/parameters");
  if (ps.empty() || ps.size() > 4) cx.Fail("/parameters", "expected 1 to 4 parameters");
  std::set<std::string> names;
  for (size_t i = 0; i < ps.size(); ++i) {
    const std::string pp = "/parameters/" + std::to_string(i);
    cx.CheckKeys(ps[i], "parameters[]", pp);
    TuneParameter p;
    p.name =
        cx.OneOf(ps[i]["name"], pp + "/name", {"alpha_per_N", "beta_s_per_N", "U", "sigma_max"});
    if (!names.insert(p.name).second) cx.Fail(pp + "/name", "\"" + p.name + "\" repeats");
    p.low = cx.Number(ps[i]["low"], pp + "/low");
    p.high = cx.Number(ps[i]["high"], pp + "/high");
    if (ps[i].contains("scale"))
      p.log = cx.OneOf(ps[i]["scale"], pp + "/scale", {"log", "linear"}) == "log";
    if (p.low < 0)
      cx.Fail(pp + "/low", "must be >= 0 (every DAHI key is), got " + ps[i]["low"].dump());
    if (p.log && p.low <= 0) cx.Fail(pp + "/low", "must be > 0 on a log scale");
    if (!(p.high > p.low)) cx.Fail(pp + "/high", "must be greater than low");
    if (p.name == "sigma_max" && p.high > 1) cx.Fail(pp + "/high", "sigma_max is at most 1");
    if (ps[i].contains("start")) {
      p.has_start = true;
      p.start = cx.Number(ps[i]["start"], pp + "/start");
      if (p.start < p.low || p.start > p.high)
        cx.Fail(pp + "/start", "must lie within [low, high], got " + ps[i]["start"].dump());
    }
    s.parameters.push_back(p);
  }

  const json& ob = doc["objective"];
  cx.CheckKeys(ob, "objective", "/objective");
  if (ob.contains("terms")) {
    const json& ts = cx.List(ob["terms"], "/objective/terms");
    for (size_t i = 0; i < ts.size(); ++i) {
      const std::string tp = "/objective/terms/" + std::to_string(i);
      cx.CheckKeys(ts[i], "terms[]", tp);
      TuneTerm t;
      t.pointer = cx.Pointer(ts[i]["metric"], tp + "/metric");
      if (ts[i].contains("weight")) t.weight = cx.Number(ts[i]["weight"], tp + "/weight");
      if (ts[i].contains("reduce"))
        t.max_reduce = cx.OneOf(ts[i]["reduce"], tp + "/reduce", {"mean", "max"}) == "max";
      s.terms.push_back(t);
    }
  }
  if (ob.contains("limits")) {
    const json& ls = cx.List(ob["limits"], "/objective/limits");
    for (size_t i = 0; i < ls.size(); ++i) {
      const std::string lp = "/objective/limits/" + std::to_string(i);
      cx.CheckKeys(ls[i], "limits[]", lp);
      TuneLimit l;
      l.pointer = cx.Pointer(ls[i]["metric"], lp + "/metric");
      if (ls[i].contains("max") == ls[i].contains("min"))
        cx.Fail(lp, "needs exactly one of max, min");
      l.upper = ls[i].contains("max");
      l.bound = cx.Number(ls[i][l.upper ? "max" : "min"], lp + (l.upper ? "/max" : "/min"));
      if (ls[i].contains("weight")) {
        l.weight = cx.Number(ls[i]["weight"], lp + "/weight");
        if (l.weight < 0) cx.Fail(lp + "/weight", "must be >= 0, got " + ls[i]["weight"].dump());
      }
      s.limits.push_back(l);
    }
  }
  if (s.terms.empty() && s.limits.empty())
    cx.Fail("/objective", "needs at least one term or limit");
  if (ob.contains("failed_run_cost")) {
    s.failed_run_cost = cx.Number(ob["failed_run_cost"], "/objective/failed_run_cost");
    if (s.failed_run_cost < 0) cx.Fail("/objective/failed_run_cost", "must be >= 0");
  }

  if (doc.contains("algorithm"))
    s.algorithm = cx.OneOf(doc["algorithm"], "/algorithm", TuneAlgorithms());
  if (doc.contains("max_evaluations"))
    s.max_evaluations = cx.Integer(doc["max_evaluations"], "/max_evaluations", 1, 100000);
  if (doc.contains("starts")) s.starts = cx.Integer(doc["starts"], "/starts", 1, 64);
  if (doc.contains("seed"))
    s.seed = static_cast<std::uint64_t>(cx.Integer(doc["seed"], "/seed", 0, 1LL << 53));
  if (doc.contains("xtol_rel")) {
    s.xtol_rel = cx.Number(doc["xtol_rel"], "/xtol_rel");
    if (s.xtol_rel <= 0) cx.Fail("/xtol_rel", "must be > 0, got " + doc["xtol_rel"].dump());
  }
  if (doc.contains("initial_step")) {
    s.initial_step = cx.Number(doc["initial_step"], "/initial_step");
    if (s.initial_step <= 0 || s.initial_step > 1)
      cx.Fail("/initial_step", "must lie in (0, 1], got " + doc["initial_step"].dump());
  }
  if (doc.contains("keep_series")) s.keep_series = cx.Bool(doc["keep_series"], "/keep_series");
  s.preset_name = s.name;
  if (doc.contains("preset_name")) {
    s.preset_name = cx.String(doc["preset_name"], "/preset_name");
    if (!IsPlainName(s.preset_name, 100))
      cx.Fail("/preset_name",
              "\"" + s.preset_name + "\" must be 1-100 letters, digits, '.', '_' or '-'");
  }
  return s;
}

TuneSpec LoadTuneFile(const std::string& path) {
  return LoadTuneJson(LoadStrictJsonFile(path), path);
}

void PrintTuneReference(std::FILE* out) {
  std::fprintf(
      out,
      "# Tune file reference\n\n"
      "<!-- generated by scripts/make_docs_reference.sh; do not edit -->\n\n"
      "Generated by `forcebench tune --reference` from the key table the tune-file loader\n"
      "checks against. Loading is as strict as for scenarios and sweeps: an unknown or\n"
      "duplicate key, a wrong type, a value out of range or a missing required key is an\n"
      "error naming the file and the JSON pointer (exit 2). Whether every run is a DAHI\n"
      "controller of the tuned mode, and every candidate fits its scenario, is checked\n"
      "before anything runs.\n\n");
  PrintKeyTables(out, Keys(),
                 {{"", "Top level"},
                  {"runs[]", "`/training/N`, `/validation/N`"},
                  {"parameters[]", "`/parameters/N`"},
                  {"objective", "`/objective`"},
                  {"terms[]", "`/objective/terms/N`"},
                  {"limits[]", "`/objective/limits/N`"}});
}

}  // namespace fb
