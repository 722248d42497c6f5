// The regression gate's comparator, claims and outputs on the fixture result folders
// tests/data/gate/run1 and run2 (hand-written metrics.json files, one run per case, each beside a
// stand-in scenario.resolved.json and model.xml) and the baseline tests/data/gate/baseline.json
// made from run1 before baselines recorded inputs (schema 1); and the inputs a baseline records.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <sstream>

#include "core/errors.h"
#include "core/file_text.h"
#include "core/sha256.h"
#include "gate/baseline.h"
#include "gate/claims.h"
#include "gate/report.h"
#include "scenario/json_strict.h"
#include "support/test_support.h"

namespace fb::gate {
namespace {

using nlohmann::json;

std::string Data(const std::string& p) { return test::SourceDir() + "/tests/data/gate/" + p; }
Baseline FixtureBaseline() {
  return ParseBaseline(LoadStrictJsonFile(Data("baseline.json")), "baseline.json");
}
RunSet Load(const std::string& folder) { return LoadResults({Data(folder)}, LoadStrictJsonFile); }

// The rows of run2 against the baseline, keyed "run metric".
std::map<std::string, BaselineRow> Run2Rows() {
  const Baseline b = FixtureBaseline();
  const RunSet runs = Load("run2");
  std::map<std::string, BaselineRow> out;
  for (const BaselineRow& r : CompareToBaseline(b, runs, {})) out[r.run + " " + r.metric] = r;
  for (const BaselineRow& r : NewRuns({b}, runs)) out[r.run + " " + r.metric] = r;
  return out;
}

const char* const kOver = "/force_true/contact/overshoot_pct";
const char* const kRmse = "/force_true/tracking/rmse_N";
const char* const kSigma = "/telemetry/sigma/tracking/mean";

TEST(GateResults, LoadsRunFoldersOfSchema1And2) {
  const RunSet runs = Load("run2");
  EXPECT_EQ(runs.size(), 12u);
  EXPECT_EQ(runs.at("v2")["schema_version"], 2);
  EXPECT_EQ(Lookup(runs.at("v2"), "/stability/verdict").text, "oscillating");
  // A single run folder works as well.
  EXPECT_EQ(LoadResults({Data("run2/equal")}, LoadStrictJsonFile).size(), 1u);
}

TEST(GateResults, RejectsUnknownSchemaAndDuplicateNames) {
  RunSet runs;
  json m = {{"schema_version", 4}, {"name", "x"}};
  EXPECT_THROW(
      {
        try {
          AddRun(runs, m, "r/x/metrics.json");
        } catch (const InputError& e) {
          EXPECT_STREQ(e.what(),
                       "r/x/metrics.json: /schema_version: expected metrics schema_version 1, 2 "
                       "or 3, got 4");
          throw;
        }
      },
      InputError);
  m["schema_version"] = 1;
  AddRun(runs, m, "a");
  EXPECT_THROW(AddRun(runs, m, "b"), InputError);
  EXPECT_THROW(LoadResults({Data("no-such-folder")}, LoadStrictJsonFile), InputError);
}

TEST(GateInputs, Sha256OfKnownTexts) {
  // FIPS 180-4's one- and two-block examples (56 bytes leave no room for the length), and
  // 1000 bytes: 15 blocks and a tail.
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000, 'a')),
            "41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3");
}

TEST(GateInputs, CanonicalFormSortsKeysAndFixesNumbers) {
  const json a = json::parse(R"({"b": 1.0, "a": [0.1, 2, "x"], "c": {"z": null, "y": true}})");
  EXPECT_EQ(CanonicalJson(a), R"({"a":[0.10000000000000001,2,"x"],"b":1,"c":{"y":true,"z":null}})");
  // The same values written otherwise: other key order, 1e-1, 2.0, 1.
  const json b = json::parse(R"({"c": {"y": true, "z": null}, "a": [1e-1, 2.0, "x"], "b": 1})");
  EXPECT_EQ(CanonicalJson(b), CanonicalJson(a));
  // 17 digits tell every two doubles apart: the next double above 0.1 is another text.
  EXPECT_NE(CanonicalJson(json(std::nextafter(0.1, 1.0))), CanonicalJson(json(0.1)));
  EXPECT_EQ(CanonicalJson(json(-0.0)), "0");
}

TEST(GateInputs, ReadFromTheRunFolderWithoutNameDescriptionOutputsOrPreset) {
  const std::string dir = test::TempDir("gate-inputs");
  test::WriteFile(dir + "/scenario.resolved.json",
                  R"({"schema_version": 1, "name": "r", "description": "prose", "seed": 3,
                      "control": {"period_s": 0.004,
                                  "controller": {"type": "vd", "preset": "/home/me/p.json",
                                                 "gain": 2.0}},
                      "outputs": {"key_frames": true}})");
  test::WriteFile(dir + "/model.xml", "<mujoco/>\n");
  const json metrics = {{"controller",
                         {{"type", "vd"},
                          {"plugin", "/opt/build/libvd.so"},
                          {"plugin_sha256", std::string(64, 'c')}}},
                        {"context", {{"forcebench_version", "0.1.0"}, {"mujoco_version", 222}}}};
  std::vector<std::string> missing;
  const json in = ReadRunInputs(dir, metrics, LoadStrictJsonFile, &missing);
  EXPECT_TRUE(missing.empty());
  const json scenario = {
      {"schema_version", 1},
      {"seed", 3},
      {"control", {{"period_s", 0.004}, {"controller", {{"type", "vd"}, {"gain", 2}}}}}};
  EXPECT_EQ(in["scenario"], scenario);
  EXPECT_EQ(in["scenario_sha256"], Sha256Hex(CanonicalJson(scenario)));
  // sha256sum of "<mujoco/>\n".
  EXPECT_EQ(in["model_sha256"], "0b0fa4b1246dbf07768880ec3b961b2eadf81cc75658a6b389f0b174ba97f40f");
  // The plugin by its file's name: the same build elsewhere is the same controller.
  EXPECT_EQ(
      in["controller"],
      json({{"type", "vd"}, {"plugin", "libvd.so"}, {"plugin_sha256", std::string(64, 'c')}}));
  EXPECT_EQ(in["forcebench_version"], "0.1.0");
  EXPECT_EQ(in["mujoco_version"], 222);
  const json none = ReadRunInputs(dir + "/nothing-here", metrics, LoadStrictJsonFile, &missing);
  EXPECT_EQ(missing, (std::vector<std::string>{"scenario.resolved.json", "model.xml"}));
  EXPECT_FALSE(none.contains("scenario_sha256"));
}

TEST(GateInputs, DiffNamesScenarioPointersFilesControllerAndVersions) {
  const json rec = {
      {"scenario_sha256", std::string(64, 'a')},
      {"scenario",
       {{"seed", 1}, {"workpiece", {{"profile", "sine"}, {"sine_amplitude_m", 0.003}}}}},
      {"model_sha256", std::string(64, 'b')},
      {"controller",
       {{"type", "vd"}, {"plugin", "libvd.so"}, {"plugin_sha256", std::string(64, 'c')}}},
      {"forcebench_version", "0.1.0"},
      {"mujoco_version", 222}};
  EXPECT_TRUE(DiffInputs(rec, rec).empty());
  json cur = rec;
  cur["scenario_sha256"] = std::string(64, 'd');
  cur["scenario"]["workpiece"]["profile"] = "slope";
  cur["scenario"]["workpiece"].erase("sine_amplitude_m");
  cur["scenario"]["task"] = {{"force_N", 20}};
  cur["model_sha256"] = std::string(64, 'e');
  cur["controller"]["plugin"] = "libother.so";
  cur["controller"]["plugin_sha256"] = std::string(64, 'f');
  cur["forcebench_version"] = "0.2.0";
  cur.erase("mujoco_version");
  EXPECT_EQ(DiffInputs(rec, cur),
            (std::vector<std::string>{
                "/task: (none) → {\"force_N\":20}", "/workpiece/profile: \"sine\" → \"slope\"",
                "/workpiece/sine_amplitude_m: 0.003 → (none)",
                "model.xml: sha256 bbbbbbbbbbbb… → eeeeeeeeeeee…",
                "controller plugin: \"libvd.so\" → \"libother.so\"",
                "controller plugin sha256: cccccccccccc… → ffffffffffff…",
                "forcebench version: \"0.1.0\" → \"0.2.0\"", "MuJoCo version: 222 → (none)"}));
  // A hash that differs while the stored scenarios agree (an edited file) is named by the file.
  json edited = rec;
  edited["scenario_sha256"] = std::string(64, '9');
  EXPECT_EQ(
      DiffInputs(rec, edited),
      (std::vector<std::string>{"scenario.resolved.json: sha256 aaaaaaaaaaaa… → 999999999999…"}));
  // A run folder without its files passes for nothing.
  const json bare = {
      {"controller", rec["controller"]}, {"forcebench_version", "0.1.0"}, {"mujoco_version", 222}};
  EXPECT_EQ(DiffInputs(rec, bare),
            (std::vector<std::string>{"scenario.resolved.json: sha256 aaaaaaaaaaaa… → (none)",
                                      "model.xml: sha256 bbbbbbbbbbbb… → (none)"}));
}

// Inputs for each run of runs: the same stand-in scenario, model and controller.
InputSet SameInputs(const RunSet& runs) {
  InputSet in;
  const json scenario = {{"seed", 1}};
  for (const auto& [name, doc] : runs)
    in[name] = {{"scenario", scenario},
                {"scenario_sha256", Sha256Hex(CanonicalJson(scenario))},
                {"model_sha256", Sha256Hex("<mujoco/>")},
                {"controller", {{"type", "hi"}}},
                {"forcebench_version", "0.1.0"},
                {"mujoco_version", 222}};
  return in;
}

TEST(GateBaseline, ARunMadeFromOtherInputsIsItsOwnVerdictAndFailsUnlessAllowed) {
  const RunSet runs = Load("run1");
  const InputSet in = SameInputs(runs);
  const json doc = MakeBaseline(runs, in, {kOver}, DefaultTolerancesJson(), "d");
  EXPECT_EQ(doc["schema_version"], 2);
  EXPECT_EQ(doc["runs"]["worse"]["inputs"], in.at("worse"));
  const Baseline b = ParseBaseline(doc, "b.json");
  EXPECT_EQ(InputsWarning(b), "");
  for (const BaselineRow& r : CompareToBaseline(b, runs, in))
    EXPECT_EQ(r.verdict, Verdict::kPass) << r.run << " " << r.metric << " " << r.note;

  InputSet changed = in;
  changed["worse"]["scenario"]["seed"] = 2;
  changed["worse"]["scenario_sha256"] = Sha256Hex(CanonicalJson(changed["worse"]["scenario"]));
  CheckReport rep;
  rep.baseline = CompareToBaseline(b, runs, changed, {"worse"});
  ASSERT_EQ(rep.baseline.size(), 3u);  // the inputs, the outcome, the overshoot
  const BaselineRow& c = rep.baseline[0];
  EXPECT_EQ(c.metric, "(inputs)");
  EXPECT_EQ(c.verdict, Verdict::kInputChanged);
  EXPECT_EQ(c.note, "made from other inputs: /seed: 1 → 2");
  EXPECT_EQ(SummaryLine(rep), "2 passed, 1 failed");  // the outcome and the overshoot pass
  EXPECT_EQ(DetailLine(rep), "1 run made from other inputs (fails without --allow-input-change)");
  rep.allow_input_change = true;
  EXPECT_EQ(SummaryLine(rep), "3 passed, 0 failed");
  EXPECT_EQ(DetailLine(rep), "1 run made from other inputs (allowed)");

  // Runs held in memory, without folders, cannot show the inputs the baseline recorded.
  const auto bare = CompareToBaseline(b, runs, {}, {"equal"});
  EXPECT_EQ(bare[0].verdict, Verdict::kInputChanged);
  EXPECT_EQ(bare[0].note.rfind("made from other inputs: scenario.resolved.json: sha256 ", 0), 0u)
      << bare[0].note;

  // baseline --update names what it records anew.
  const Baseline after =
      ParseBaseline(MakeBaseline(runs, changed, {kOver}, DefaultTolerancesJson(), "d"), "b.json");
  EXPECT_EQ(DiffBaselines(b, after), (std::vector<std::string>{"worse input /seed: 1 → 2"}));
  const std::vector<std::string> recorded = DiffBaselines(FixtureBaseline(), after);
  EXPECT_NE(std::find(recorded.begin(), recorded.end(), "worse: inputs recorded (none before)"),
            recorded.end());
}

TEST(GateBaseline, BaselinesWithoutInputsAreReadWithAWarning) {
  EXPECT_EQ(FixtureBaseline().schema_version, 1);
  EXPECT_EQ(InputsWarning(FixtureBaseline()),
            "baseline.json: made before baselines recorded what produced each run "
            "(schema_version 1): a run made from another scenario, model or controller passes "
            "on matching numbers; refresh it with forcebench baseline RESULTS -o baseline.json "
            "--update");
  const RunSet runs = Load("run1");
  json doc = MakeBaseline(runs, SameInputs(runs), {kOver}, DefaultTolerancesJson(), "d");
  doc["runs"]["worse"].erase("inputs");
  EXPECT_EQ(InputsWarning(ParseBaseline(doc, "b.json")),
            "b.json: 1 of 12 runs record no inputs (worse): a run made from another scenario, "
            "model or controller passes on matching numbers; refresh it with forcebench "
            "baseline RESULTS -o b.json --update");
}

TEST(GateBaseline, MakeBaselineFromRun1ReproducesTheFixture) {
  const json fixture = LoadStrictJsonFile(Data("baseline.json"));
  const json made = MakeBaseline(Load("run1"), {}, {kOver, kRmse, kSigma, "/stability/verdict"},
                                 fixture["tolerances"], fixture["description"]);
  EXPECT_EQ(made["runs"], fixture["runs"]);  // no inputs given, none recorded
  EXPECT_EQ(made["tolerances"], fixture["tolerances"]);
  EXPECT_EQ(made["metrics"], fixture["metrics"]);
  // /stability/verdict exists only in the schema-2 run, so only it records one.
  EXPECT_TRUE(made["runs"]["v2"]["metrics"].contains("/stability/verdict"));
  EXPECT_FALSE(made["runs"]["equal"]["metrics"].contains("/stability/verdict"));
}

TEST(GateBaseline, Run1AgainstItsOwnBaselineAllPass) {
  const auto rows = CompareToBaseline(FixtureBaseline(), Load("run1"), {});
  // Per run the outcome and 3 metrics (null ones included), and v2's stability verdict.
  EXPECT_EQ(rows.size(), 12u * (1 + 3) + 1);
  for (const BaselineRow& r : rows) EXPECT_EQ(r.verdict, Verdict::kPass) << r.run << r.metric;
  EXPECT_TRUE(NewRuns({FixtureBaseline()}, Load("run1")).empty());
}

TEST(GateBaseline, EqualAndWithinTolerancePass) {
  auto rows = Run2Rows();
  for (const char* m : {kOver, kRmse, kSigma, "/outcome/status"})
    EXPECT_EQ(rows.at(std::string("equal ") + m).verdict, Verdict::kPass) << m;
  // overshoot 10 -> 10.6: allowed 0.5 + 0.02·10 = 0.7 upwards.
  const BaselineRow& o = rows.at(std::string("within ") + kOver);
  EXPECT_EQ(o.verdict, Verdict::kPass);
  EXPECT_EQ(o.allowed, "+0.7");
  EXPECT_EQ(o.delta, "+0.6");
  EXPECT_EQ(o.delta_pct, "+6 %");
  EXPECT_EQ(rows.at(std::string("within ") + kRmse).verdict, Verdict::kPass);   // +0.0035 of 0.004
  EXPECT_EQ(rows.at(std::string("within ") + kSigma).verdict, Verdict::kPass);  // +0.0009 of 0.001
  // A per-run override widens one metric of one run: 10 -> 11.5 within abs 2 + 0.2.
  EXPECT_EQ(rows.at(std::string("override ") + kOver).verdict, Verdict::kPass);
  EXPECT_EQ(rows.at(std::string("override ") + kOver).allowed, "+2.2");
}

TEST(GateBaseline, BeyondToleranceFailsOrImprovesByDirection) {
  auto rows = Run2Rows();
  const BaselineRow& o = rows.at(std::string("worse ") + kOver);  // 10 -> 10.8 > 0.7
  EXPECT_EQ(o.verdict, Verdict::kFail);
  EXPECT_EQ(o.note, "higher than the baseline by 0.8, allowed 0.7");
  EXPECT_EQ(rows.at(std::string("worse ") + kRmse).verdict, Verdict::kFail);  // +0.0045 > 0.004
  // higher_is_worse: the same distance downwards is an improvement, which passes.
  EXPECT_EQ(rows.at(std::string("better ") + kOver).verdict, Verdict::kImproved);  // -0.8
  EXPECT_EQ(rows.at(std::string("better ") + kRmse).verdict, Verdict::kImproved);  // -0.005
  // two_sided: beyond 2 % either way fails.
  EXPECT_EQ(rows.at(std::string("worse ") + kSigma).verdict, Verdict::kFail);   // +2.2 %
  EXPECT_EQ(rows.at(std::string("better ") + kSigma).verdict, Verdict::kFail);  // -2.2 %
  EXPECT_EQ(rows.at(std::string("better ") + kSigma).note,
            "lower than the baseline by 0.0011, allowed 0.001");
}

TEST(GateBaseline, NullMissingNewOutcomeAndZeroAreReportedDistinctly) {
  auto rows = Run2Rows();
  EXPECT_EQ(rows.at(std::string("null ") + kOver).verdict, Verdict::kFail);
  EXPECT_EQ(rows.at(std::string("null ") + kOver).note, "became null");
  EXPECT_EQ(rows.at(std::string("null ") + kRmse).verdict, Verdict::kPass);  // null, still null
  EXPECT_EQ(rows.at(std::string("null ") + kSigma).note, "was null, now a number");

  const BaselineRow& missing = rows.at("missing (run)");
  EXPECT_EQ(missing.verdict, Verdict::kFail);
  EXPECT_EQ(missing.note, "run missing from the results");
  EXPECT_EQ(rows.at(std::string("lost-metric ") + kRmse).note, "metric missing from metrics.json");

  const BaselineRow& fresh = rows.at("new (run)");
  EXPECT_EQ(fresh.verdict, Verdict::kNew);
  CheckReport rules;
  EXPECT_FALSE(rules.Fails(fresh.verdict));
  rules.strict = true;
  EXPECT_TRUE(rules.Fails(fresh.verdict));

  const BaselineRow& out = rows.at("outcome /outcome/status");
  EXPECT_EQ(out.verdict, Verdict::kFail);
  EXPECT_EQ(out.note,
            "outcome changed from completed to diverged: MuJoCo warning: bad qacc at tick 812");
  EXPECT_EQ(rows.at(std::string("outcome ") + kOver).verdict, Verdict::kPass);

  // A baseline of 0 with only a relative tolerance admits no change at all...
  const BaselineRow& z = rows.at(std::string("zero ") + kSigma);
  EXPECT_EQ(z.verdict, Verdict::kFail);
  EXPECT_EQ(z.note,
            "baseline 0 with only a relative tolerance: any change fails (give an abs tolerance)");
  EXPECT_EQ(z.delta_pct, "");
  EXPECT_EQ(rows.at(std::string("zero-equal ") + kSigma).verdict, Verdict::kPass);
  // ...while an abs tolerance covers a zero baseline (0 -> 0.0005, allowed 0.001).
  EXPECT_EQ(rows.at(std::string("zero ") + kRmse).verdict, Verdict::kPass);

  // Schema 2: the verdict string is compared; /timing (wall time 1 -> 0.2 s) never is.
  EXPECT_EQ(rows.at("v2 /stability/verdict").verdict, Verdict::kFail);
  EXPECT_EQ(rows.at("v2 /stability/verdict").note, "changed from settled to oscillating");
  for (const auto& [key, r] : rows) EXPECT_FALSE(IsUngatedPointer(r.metric)) << key;
}

TEST(GateBaseline, CountsAndOnly) {
  CheckReport rep;
  const RunSet runs = Load("run2");
  rep.baseline = CompareToBaseline(FixtureBaseline(), runs, {});
  const auto fresh = NewRuns({FixtureBaseline()}, runs);
  rep.baseline.insert(rep.baseline.end(), fresh.begin(), fresh.end());
  const Counts c = rep.Count();
  // Failures: worse ×3, better σ, null ×2, missing run, lost metric, outcome, zero σ, verdict.
  EXPECT_EQ(c.failed, 11);
  EXPECT_EQ(c.improved, 2);
  EXPECT_EQ(c.fresh, 1);
  EXPECT_EQ(c.passed + c.failed + c.fresh, static_cast<int>(rep.baseline.size()));
  EXPECT_EQ(SummaryLine(rep), std::to_string(c.passed) + " passed, 11 failed");
  rep.strict = true;
  EXPECT_EQ(rep.Count().failed, 12);
  // --only selects runs of the baseline and of the results.
  const auto only = CompareToBaseline(FixtureBaseline(), runs, {}, {"w*"});
  for (const BaselineRow& r : only) EXPECT_TRUE(r.run == "within" || r.run == "worse") << r.run;
  EXPECT_EQ(only.size(), 8u);
}

void ExpectInputError(const json& doc, const std::string& message, bool claims = false) {
  try {
    if (claims)
      ParseClaims(doc, "c.json");
    else
      ParseBaseline(doc, "b.json");
    ADD_FAILURE() << "no error for " << doc.dump();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(GateBaseline, BadBaselineFilesNameFileAndPointer) {
  const json good = LoadStrictJsonFile(Data("baseline.json"));
  json b = good;
  b["runs"]["equal"]["metrics"]["/context/wall_time_s"] = 1.0;
  ExpectInputError(b,
                   "b.json: /runs/equal/metrics/~1context~1wall_time_s: /context/wall_time_s is "
                   "under /timing or /context, which the gate never compares (they depend on the "
                   "machine, not on the controller)");
  b = good;
  b["tolerances"]["metrics"][kOver]["direction"] = "up";
  ExpectInputError(b,
                   "b.json: /tolerances/metrics/~1force_true~1contact~1overshoot_pct/direction: "
                   "expected two_sided, higher_is_worse or lower_is_worse, got \"up\"");
  b = good;
  b["tolerances"]["default"]["rel"] = -0.1;
  ExpectInputError(b, "b.json: /tolerances/default/rel: expected a number >= 0, got -0.1");
  b = good;
  b["runs"]["equal"]["outcome"] = "fine";
  ExpectInputError(b,
                   "b.json: /runs/equal/outcome: expected completed, diverged or invalid_output, "
                   "got fine");
  b = good;
  b["tolerance"] = json::object();
  ExpectInputError(b,
                   "b.json: /tolerance: unknown key (allowed: description, kind, made_from, "
                   "metrics, runs, schema_version, tolerances)");
  b = good;
  b["runs"]["equal"]["metrics"]["/force_true/contact/peak_force_N"] = 33.0;
  ExpectInputError(b,
                   "b.json: /runs/equal/metrics/~1force_true~1contact~1peak_force_N: is not in "
                   "the baseline's /metrics list");
  b = good;
  b["tolerances"]["runs"]["nobody"] = json::object();
  ExpectInputError(b, "b.json: /tolerances/runs/nobody: names a run the baseline lacks");
  b = good;
  b["schema_version"] = 3;
  ExpectInputError(b, "b.json: /schema_version: expected baseline schema_version 1 or 2, got 3");
  // Inputs: only from schema 2 on, every key known, a hash of 64 hex digits.
  b = good;
  b["runs"]["equal"]["inputs"] = json::object();
  ExpectInputError(b, "b.json: /runs/equal/inputs: unknown key (allowed: metrics, outcome)");
  b["schema_version"] = 2;
  b["runs"]["equal"]["inputs"] = {{"model_sha256", "abc"}};
  ExpectInputError(b,
                   "b.json: /runs/equal/inputs/model_sha256: expected a SHA-256 (64 lower-case "
                   "hex digits), got \"abc\"");
  b["runs"]["equal"]["inputs"] = {{"controller", {{"type", "hi"}, {"plugin_hash", "x"}}}};
  ExpectInputError(b,
                   "b.json: /runs/equal/inputs/controller/plugin_hash: unknown key (allowed: "
                   "plugin, plugin_sha256, type)");
  b["runs"]["equal"]["inputs"] = {{"scenario", "plane"}};
  ExpectInputError(b,
                   "b.json: /runs/equal/inputs/scenario: expected the resolved scenario (an "
                   "object)");
  // Duplicate keys are rejected by the strict loader, with file and pointer.
  try {
    ParseStrictJson("{\"runs\": {\"a\": 1, \"a\": 2}}", "d.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("d.json: /runs/a: duplicate key"), std::string::npos)
        << e.what();
  }
}

json ClaimsDoc(const std::string& relation) {
  return json{
      {"schema_version", 1},
      {"kind", "forcebench-claims"},
      {"suite", "fixture"},
      {"metrics", {{"over", kOver}, {"rmse", kRmse}}},
      {"constants", {{"k", 0.5}}},
      {"claims", {{{"id", "c"}, {"section", "test"}, {"text", "t"}, {"relation", relation}}}}};
}

TEST(GateClaims, RelationsEvaluateWithTheirNumbers) {
  const RunSet runs = Load("run2");  // over: within 10.6, worse 10.8, better 9.2
  auto eval = [&](const std::string& rel) {
    return EvaluateClaims(ParseClaims(ClaimsDoc(rel), "c.json"), runs).at(0);
  };
  ClaimRow r = eval("over[better] < over[within] < over[worse]");
  EXPECT_EQ(r.verdict, Verdict::kPass);
  EXPECT_EQ(r.values, "9.2 < 10.6 < 10.8");
  r = eval("over[worse] <= over[within]");
  EXPECT_EQ(r.verdict, Verdict::kFail);
  EXPECT_EQ(r.values, "10.8 <= 10.6");
  r = eval("abs(over[better] - over[worse]) >= 2 * (0.8 - k) + max(1, 0.5) * 1e-3");
  EXPECT_EQ(r.verdict, Verdict::kPass);  // 1.6 >= 0.601
  EXPECT_EQ(r.values, "1.6 >= 0.601");
  r = eval("-over[within] / 2 > min(-6, -5.2)");
  EXPECT_EQ(r.values, "-5.3 > -6");
  EXPECT_EQ(r.verdict, Verdict::kPass);
  // A null metric or a missing run fails the claim and says why.
  r = eval("over[null] < 1");
  EXPECT_EQ(r.verdict, Verdict::kFail);
  EXPECT_EQ(r.values, "null /force_true/contact/overshoot_pct is null");
  EXPECT_EQ(r.note, "cannot evaluate: null /force_true/contact/overshoot_pct is null");
  EXPECT_EQ(eval("over[gone] < 1").values, "run gone is not in the results");
}

TEST(GateClaims, ForeachAndExpectedToFail) {
  json doc = ClaimsDoc("over[${r}] < 10.7");
  doc["claims"][0]["id"] = "below-${r}";
  doc["claims"][0]["foreach"] = {{"r", {"within", "worse"}}};
  json x = doc["claims"][0];
  x["id"] = "x-${r}";
  x["expected_to_fail"] = "${r} is known to overshoot";
  doc["claims"].push_back(x);
  const Claims c = ParseClaims(doc, "c.json");
  ASSERT_EQ(c.claims.size(), 4u);
  EXPECT_EQ(c.claims[1].id, "below-worse");
  const auto rows = EvaluateClaims(c, Load("run2"));
  EXPECT_EQ(rows[0].verdict, Verdict::kPass);
  EXPECT_EQ(rows[1].verdict, Verdict::kFail);
  EXPECT_EQ(rows[2].verdict, Verdict::kUnexpectedPass);
  EXPECT_EQ(rows[3].verdict, Verdict::kExpectedFail);
  EXPECT_EQ(rows[3].note, "expected to fail: worse is known to overshoot");
  CheckReport rep;
  rep.claims = rows;
  EXPECT_EQ(SummaryLine(rep), "2 passed, 1 failed");
  EXPECT_EQ(DetailLine(rep),
            "1 expected failure, 1 unexpected pass (expected-to-fail claim holds)");
}

TEST(GateClaims, BadClaimsFilesNameFileAndPointer) {
  ExpectInputError(ClaimsDoc("over[a] <"),
                   "c.json: /claims/0/relation: \"over[a] <\": position 10: unexpected end", true);
  ExpectInputError(ClaimsDoc("speed[a] < 1"),
                   "c.json: /claims/0/relation: \"speed[a] < 1\": position 1: unknown metric "
                   "\"speed\" (not in the file's metrics)",
                   true);
  ExpectInputError(ClaimsDoc("over[a] + 1"),
                   "c.json: /claims/0/relation: \"over[a] + 1\": position 12: expected a "
                   "comparison (<, <=, >, >=)",
                   true);
  ExpectInputError(ClaimsDoc("over[${s}] < 1"),
                   "c.json: /claims/0/relation: unknown variable ${s} (not in foreach)", true);
  json d = ClaimsDoc("over[a] < 1");
  d["metrics"]["wall"] = "/timing/wall_time_s";
  ExpectInputError(d,
                   "c.json: /metrics/wall: /timing/wall_time_s is under /timing or /context, "
                   "which the gate never compares (they depend on the machine, not on the "
                   "controller)",
                   true);
  d = ClaimsDoc("over[a] < 1");
  d["claims"].push_back(d["claims"][0]);
  ExpectInputError(d, "c.json: /claims/1/id: duplicate claim id \"c\"", true);
  d = ClaimsDoc("over[a] < 1");
  d["claims"][0].erase("section");
  ExpectInputError(d, "c.json: /claims/0/section: missing (a string)", true);
}

TEST(GateClaims, TheSuitesClaimsFilesParse) {
  for (const char* suite : {"paper-sim", "arm-sim", "paper-exp"}) {
    const std::string f = test::SourceDir() + "/scenarios/" + suite + "/claims.json";
    const Claims c = ParseClaims(LoadStrictJsonFile(f), f);
    EXPECT_EQ(c.suite, suite);
    EXPECT_GT(c.claims.size(), 30u) << suite;
  }
}

CheckReport FixtureReport() {
  CheckReport rep;
  const RunSet runs = Load("run2");
  rep.baseline_sources = {"baseline.json"};
  rep.baseline = CompareToBaseline(FixtureBaseline(), runs, {});
  const auto fresh = NewRuns({FixtureBaseline()}, runs);
  rep.baseline.insert(rep.baseline.end(), fresh.begin(), fresh.end());
  json doc = ClaimsDoc("over[better] < over[within]");
  json x = doc["claims"][0];
  x["id"] = "x";
  x["text"] = "a <claim> & its \"reason\" | pipe";
  x["relation"] = "over[worse] < over[better]";
  x["expected_to_fail"] = "known";
  doc["claims"].push_back(x);
  rep.claims_sources = {"c.json"};
  rep.claims = EvaluateClaims(ParseClaims(doc, "c.json"), runs);
  return rep;
}

// Cells of a Markdown table row: split on | not preceded by a backslash.
size_t MarkdownCells(const std::string& line) {
  size_t n = 0;
  for (size_t i = 0; i < line.size(); ++i)
    if (line[i] == '|' && (i == 0 || line[i - 1] != '\\')) ++n;
  return n - 1;
}

TEST(GateReport, MarkdownTablesHaveOneCellPerColumn) {
  const CheckReport rep = FixtureReport();
  const std::string md = Markdown(rep);
  EXPECT_EQ(md.rfind("# forcebench check: FAILED — ", 0), 0u) << md;
  std::istringstream in(md);
  std::string line;
  size_t columns = 0, rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '|') {
      columns = 0;
      continue;
    }
    if (columns == 0) {
      columns = MarkdownCells(line);
      continue;
    }
    EXPECT_EQ(MarkdownCells(line), columns) << line;
    ++rows;
  }
  // 2 claims + every baseline row that is not a plain pass (+ the 2 separator lines).
  int not_pass = 0;
  for (const BaselineRow& r : rep.baseline) not_pass += r.verdict != Verdict::kPass;
  EXPECT_EQ(rows, 2u + 2u + static_cast<size_t>(not_pass));
  // Escaped for Markdown: no HTML, no cell's end.
  EXPECT_NE(md.find("a \\<claim> & its \"reason\" \\| pipe"), std::string::npos) << md;
}

TEST(GateReport, JUnitParsesWithTheTableCounts) {
  const CheckReport rep = FixtureReport();
  const std::string dir = test::TempDir("junit");
  test::WriteFile(dir + "/j.xml", JUnitXml(rep));
  test::WriteFile(dir + "/count.py",
                  "import sys, xml.etree.ElementTree as E\n"
                  "r = E.parse(sys.argv[1]).getroot()\n"
                  "cases = r.findall('testsuite/testcase')\n"
                  "f = sum(1 for c in cases if c.find('failure') is not None)\n"
                  "s = sum(1 for c in cases if c.find('skipped') is not None)\n"
                  "suites = sum(int(x.get('tests')) for x in r.findall('testsuite'))\n"
                  "print(r.tag, r.get('tests'), r.get('failures'), r.get('skipped'), len(cases), "
                  "f, s, suites)\n");
  const std::string cmd = "python3 " + dir + "/count.py " + dir + "/j.xml > " + dir + "/out";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Counts c = rep.Count();
  const int tests = c.passed + c.failed + c.expected_failures + c.fresh;
  const int skipped = c.expected_failures + c.fresh;
  const std::string t = std::to_string(tests), f = std::to_string(c.failed),
                    s = std::to_string(skipped);
  EXPECT_EQ(test::ReadFile(dir + "/out"),
            "testsuites " + t + " " + f + " " + s + " " + t + " " + f + " " + s + " " + t + "\n");
  EXPECT_EQ(c.failed, 11);  // the baseline's; the failing claim is expected to fail
  EXPECT_EQ(c.expected_failures, 1);
}

// Per test case of the fixture report: "classname name time | failure message | failure text |
// system-out", as python's xml.etree reads them.
std::map<std::string, std::vector<std::string>> JUnitCases(const CheckReport& rep) {
  const std::string dir = test::TempDir("junit-cases");
  test::WriteFile(dir + "/j.xml", JUnitXml(rep));
  test::WriteFile(
      dir + "/cases.py",
      "import sys, xml.etree.ElementTree as E\n"
      "for c in E.parse(sys.argv[1]).getroot().iter('testcase'):\n"
      "    f = c.find('failure'); o = c.find('system-out')\n"
      "    print('\\t'.join([c.get('classname') + ' ' + c.get('name'), c.get('time', '-'),\n"
      "          f.get('message') if f is not None else '-',\n"
      "          f.text if f is not None else '-', o.text if o is not None else '-']))\n");
  const std::string cmd = "python3 " + dir + "/cases.py " + dir + "/j.xml > " + dir + "/out";
  if (std::system(cmd.c_str()) != 0) return {};
  std::map<std::string, std::vector<std::string>> out;
  std::istringstream in(test::ReadFile(dir + "/out"));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, '\t');) cells.push_back(c);
    out[cells[0]] = {cells.begin() + 1, cells.end()};
  }
  return out;
}

TEST(GateReport, JUnitCarriesTheRunTimeTheImprovementAndEachFailureOnce) {
  const auto cases = JUnitCases(FixtureReport());
  ASSERT_FALSE(cases.empty());
  // worse: 10 -> 10.8 overshoot; its metrics.json's wall time is 1 s (schema 1: in /context).
  const auto& worse = cases.at(std::string("worse ") + kOver);
  EXPECT_EQ(worse[0], "1.000");
  EXPECT_EQ(worse[1], "higher than the baseline by 0.8, allowed 0.7");
  EXPECT_EQ(worse[2], std::string("worse ") + kOver +
                          ": baseline 10, current 10.8, delta +0.8, allowed +0.7");
  EXPECT_EQ(worse[3], "-");
  // v2 (schema 2) keeps it in /timing: 0.2 s.
  EXPECT_EQ(cases.at("v2 /stability/verdict")[0], "0.200");
  // An improvement passes, and says so.
  const auto& better = cases.at(std::string("better ") + kOver);
  EXPECT_EQ(better[1], "-");
  EXPECT_EQ(better[3], std::string("improved: better ") + kOver +
                           ": baseline 10, current 9.2, delta -0.8, allowed +0.7 (better than the "
                           "baseline beyond tolerance; refresh it with baseline --update)");
  // A claim has no run of its own.
  EXPECT_EQ(cases.at("c.json c")[0], "-");
}

TEST(GateReport, CheckedRunsPutFailuresFirstAndIncludeTheClaimsRuns) {
  CheckReport rep = FixtureReport();
  const std::vector<CheckedRun> runs = CheckedRuns(rep);
  std::vector<std::string> names;
  for (const CheckedRun& c : runs) names.push_back(c.run + (c.failed ? "!" : ""));
  // Failed: better (σ), lost-metric, missing, null, outcome, v2, worse, zero; then the rest.
  EXPECT_EQ(names, (std::vector<std::string>{"better!", "lost-metric!", "missing!", "null!",
                                             "outcome!", "v2!", "worse!", "zero!", "equal", "new",
                                             "override", "within", "zero-equal"}));
  // A run only a claim reads is checked too, and a run whose inputs changed comes next.
  rep.baseline.erase(std::remove_if(rep.baseline.begin(), rep.baseline.end(),
                                    [](const BaselineRow& r) { return r.run == "within"; }),
                     rep.baseline.end());
  BaselineRow changed;
  changed.run = "equal";
  changed.verdict = Verdict::kInputChanged;
  rep.allow_input_change = true;
  rep.baseline.push_back(changed);
  std::vector<std::string> after;
  for (const CheckedRun& c : CheckedRuns(rep)) after.push_back(c.run);
  EXPECT_EQ(after[8], "equal");
  EXPECT_NE(std::find(after.begin(), after.end(), "within"), after.end());
}

TEST(GateReport, HtmlTablesHaveHeadAndBody) {
  const std::string h = Html(FixtureReport(), {}, {});
  auto count = [&](const std::string& s) {
    size_t n = 0;
    for (size_t p = h.find(s); p != std::string::npos; p = h.find(s, p + 1)) ++n;
    return n;
  };
  EXPECT_GT(count("<table>"), 2u);
  EXPECT_EQ(count("<thead>"), count("<table>"));
  EXPECT_EQ(count("<tbody>"), count("<table>"));
}

TEST(GateReport, HtmlEscapesAndShowsTheVerdict) {
  const std::string h = Html(FixtureReport(), {{"force", "plots/force.png"}}, {});
  EXPECT_NE(h.find("FAILED: "), std::string::npos);
  EXPECT_NE(h.find("a &lt;claim&gt; &amp; its &quot;reason&quot; | pipe"), std::string::npos);
  EXPECT_NE(h.find("<img src=\"plots/force.png\""), std::string::npos);
  EXPECT_EQ(h.find("<claim>"), std::string::npos);
}

}  // namespace
}  // namespace fb::gate
