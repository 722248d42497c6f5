// The regression gate's comparator, claims and outputs on the fixture result folders
// tests/data/gate/run1 and run2 (hand-written metrics.json files, one run per case) and the
// baseline tests/data/gate/baseline.json made from run1.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <sstream>

#include "core/errors.h"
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
  for (const BaselineRow& r : CompareToBaseline(b, runs)) out[r.run + " " + r.metric] = r;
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

TEST(GateBaseline, MakeBaselineFromRun1ReproducesTheFixture) {
  const json fixture = LoadStrictJsonFile(Data("baseline.json"));
  const json made = MakeBaseline(Load("run1"), {kOver, kRmse, kSigma, "/stability/verdict"},
                                 fixture["tolerances"], fixture["description"]);
  EXPECT_EQ(made["runs"], fixture["runs"]);
  EXPECT_EQ(made["tolerances"], fixture["tolerances"]);
  EXPECT_EQ(made["metrics"], fixture["metrics"]);
  // /stability/verdict exists only in the schema-2 run, so only it records one.
  EXPECT_TRUE(made["runs"]["v2"]["metrics"].contains("/stability/verdict"));
  EXPECT_FALSE(made["runs"]["equal"]["metrics"].contains("/stability/verdict"));
}

TEST(GateBaseline, Run1AgainstItsOwnBaselineAllPass) {
  const auto rows = CompareToBaseline(FixtureBaseline(), Load("run1"));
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
  EXPECT_FALSE(IsFailure(fresh.verdict, false));
  EXPECT_TRUE(IsFailure(fresh.verdict, true));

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
  rep.baseline = CompareToBaseline(FixtureBaseline(), runs);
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
  const auto only = CompareToBaseline(FixtureBaseline(), runs, {"w*"});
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
  rep.baseline = CompareToBaseline(FixtureBaseline(), runs);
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
  EXPECT_EQ(md.rfind("## forcebench check: FAILED — ", 0), 0u) << md;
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
  EXPECT_NE(md.find("a <claim> & its \"reason\" \\| pipe"), std::string::npos);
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

TEST(GateReport, HtmlEscapesAndShowsTheVerdict) {
  const std::string h = Html(FixtureReport(), {{"force", "plots/force.png"}}, {});
  EXPECT_NE(h.find("FAILED: "), std::string::npos);
  EXPECT_NE(h.find("a &lt;claim&gt; &amp; its &quot;reason&quot; | pipe"), std::string::npos);
  EXPECT_NE(h.find("<img src=\"plots/force.png\""), std::string::npos);
  EXPECT_EQ(h.find("<claim>"), std::string::npos);
}

}  // namespace
}  // namespace fb::gate
