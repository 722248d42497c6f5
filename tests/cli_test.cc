// The command line as a new user meets it: files told apart by kind (a folder's other files
// skipped and counted, a file given to the wrong verb named with the verb that takes it, list
// grouped by kind), the warning for a run too short for a stability verdict, did-you-mean,
// forcebench help, argument names, --plugin on every verb that loads controllers, CLI11's
// errors in the project's words, --only that lists what it could match, run's summary.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/throttle.h"
#include "support/test_support.h"

namespace fb {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::size_t Lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// --- file kinds ------------------------------------------------------------------------------

// scenarios/ holds 3 baselines, 3 claims files, 10 presets, 3 sweeps and 2 tune files beside
// the suites' scenarios: validate takes the scenarios and says, in one line, what it skipped.
TEST(FileKinds, ValidateOnTheShippedFolderTakesItsScenarios) {
  const auto r = test::RunCli("validate scenarios/ --only 'sim-slider-plane-hi'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "ok sim-slider-plane-hi (scenarios/paper-sim/plane.json); preset paper-sim (" +
                       test::SourceDir() + "/scenarios/presets/paper-sim-hi.preset.json)\n");
  EXPECT_EQ(r.err,
            "forcebench: scenarios/: skipped 21 files that are not scenarios: 3 sweep files "
            "(forcebench sweep), 2 tune files (forcebench tune), 10 preset files "
            "(/control/controller/preset), 3 claims files (forcebench check --claims), 3 "
            "baseline files (forcebench check --baseline)\n");
}

TEST(FileKinds, RunOnASuiteFolderSkipsItsClaimsFile) {
  const std::string out = test::TempDir("kinds-run");
  const auto r = test::RunCli(
      "run scenarios/paper-sim/ --only 'sim-slider-plane-hi' "
      "--set /task/duration_s=3.2 --no-key-frames --out '" +
      out + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Has(r.err,
                  "forcebench: scenarios/paper-sim/: skipped 1 file that is not a "
                  "scenario: 1 claims file (forcebench check --claims)\n"))
      << r.err;
  EXPECT_TRUE(fs::exists(out + "/sim-slider-plane-hi/metrics.json"));
  // -q keeps the note back with the rest of the progress.
  const auto q = test::RunCli(
      "run scenarios/paper-sim/ --only 'sim-slider-plane-hi' -q "
      "--set /task/duration_s=3.2 --no-key-frames --out '" +
      out + "'");
  EXPECT_EQ(q.exit_code, 0) << q.err;
  EXPECT_EQ(q.err, "");
}

// A file given to the wrong verb: one line saying what it is and which verb takes it.
TEST(FileKinds, AFileGivenToTheWrongVerbIsNamed) {
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {"run scenarios/sweeps/sigma-map.json",
       "forcebench: error: scenarios/sweeps/sigma-map.json: this is a sweep file (it has "
       "/axes), not a scenario; forcebench sweep takes it\n"},
      {"validate scenarios/tune/tape-exp.json",
       "forcebench: error: scenarios/tune/tape-exp.json: this is a tune file (it has "
       "/training), not a scenario; forcebench tune takes it\n"},
      {"validate scenarios/paper-sim/claims.json",
       "forcebench: error: scenarios/paper-sim/claims.json: this is a claims file (it has "
       "/kind), not a scenario; forcebench check --claims takes it\n"},
      {"run scenarios/baselines/paper-sim.baseline.json",
       "forcebench: error: scenarios/baselines/paper-sim.baseline.json: this is a baseline file "
       "(it has /kind), not a scenario; forcebench check --baseline takes it\n"},
      {"validate scenarios/presets/paper-sim-hi.preset.json",
       "forcebench: error: scenarios/presets/paper-sim-hi.preset.json: this is a preset file "
       "(it has /values), not a scenario; a scenario names it in /control/controller/preset\n"},
      {"sweep scenarios/paper-sim/plane.json --dry-run",
       "forcebench: error: scenarios/paper-sim/plane.json: this is a scenario, not a sweep "
       "file; forcebench run takes it\n"},
      {"tune scenarios/sweeps/dahi-map.json --dry-run",
       "forcebench: error: scenarios/sweeps/dahi-map.json: this is a sweep file (it has /axes), "
       "not a tune file; forcebench sweep takes it\n"},
  };
  for (const Case& c : cases) {
    const auto r = test::RunCli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err, c.expect) << c.args;
  }
}

// Only what is positively another kind is skipped: a broken file in a folder is still loaded,
// and its error named.
TEST(FileKinds, ABrokenFileInAFolderIsNotSkipped) {
  const std::string dir = test::TempDir("kinds-broken");
  test::WriteFile(dir + "/a.json", "{\"schema_version\": 1, \"name\": ");
  const auto r = test::RunCli("validate '" + dir + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Has(r.err, dir + "/a.json:1:")) << r.err;
  EXPECT_EQ(Lines(r.err), 1u) << r.err;
  // A scenario's misspelt section named like a preset's key, but not of its type, stays a
  // scenario: its loader names the key.
  test::WriteFile(dir + "/a.json", R"({"schema_version": 1, "name": "a",
    "controller": {"type": "hi"}})");
  const auto typo = test::RunCli("validate '" + dir + "'");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_TRUE(Has(typo.err, dir + "/a.json: /controller: unknown key (did you mean control?)"))
      << typo.err;
}

TEST(FileKinds, ListGroupsTheFilesByKind) {
  const auto r = test::RunCli("list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string& o = r.out;
  const std::vector<std::string> headings = {
      "scenarios (in scenarios; forcebench run):\n",
      "\nsweep files (in scenarios; forcebench sweep):\n",
      "\ntune files (in scenarios; forcebench tune):\n",
      "\npreset files (in scenarios; /control/controller/preset):\n",
      "\nclaims files (in scenarios; forcebench check --claims):\n",
      "\nbaseline files (in scenarios; forcebench check --baseline):\n",
      "\ncontrollers (/control/controller/type):\n"};
  std::size_t at = 0;
  std::vector<std::size_t> pos;
  for (const std::string& h : headings) {
    at = o.find(h, at);
    ASSERT_NE(at, std::string::npos) << h << "\n" << o;
    pos.push_back(at);
  }
  // Each file under its own heading only.
  const auto section = [&](std::size_t i) { return o.substr(pos[i], pos[i + 1] - pos[i]); };
  EXPECT_TRUE(Has(section(0), "scenarios/paper-sim/plane.json")) << section(0);
  EXPECT_FALSE(Has(section(0), "sigma-map.json")) << section(0);
  EXPECT_FALSE(Has(section(0), "claims.json")) << section(0);
  EXPECT_TRUE(Has(section(1), "scenarios/sweeps/sigma-map.json")) << section(1);
  EXPECT_TRUE(Has(section(2), "scenarios/tune/tape-exp.json")) << section(2);
  EXPECT_TRUE(Has(section(3), "scenarios/presets/paper-sim-hi.preset.json")) << section(3);
  EXPECT_TRUE(Has(section(4), "scenarios/paper-sim/claims.json")) << section(4);
  EXPECT_TRUE(Has(section(5), "scenarios/baselines/paper-sim.baseline.json")) << section(5);
}

// --- a run too short for a verdict -----------------------------------------------------------

// The slider suite tracks from 1.5 s (tracking_start_s 1 plus the 0.5 s allowance): each
// quarter of the window must hold 2h + 1 = 63 samples with their whole averaging window, so
// L/4 - 31 T >= 63 T, L >= 376 T = 1.504 s: 3.004 s.
constexpr const char* kShortest = "3.004";

TEST(ShortRun, ValidateWarnsAndNamesTheShortestDuration) {
  const auto r = test::RunCli(
      "validate scenarios/paper-sim/plane.json --only '*-hi' --only '*-pi' "
      "--set /task/duration_s=2");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, std::string("forcebench: warning: scenarios/paper-sim/plane.json: 2 runs "
                               "(sim-slider-plane-hi, sim-slider-plane-pi): duration_s = 2 s is "
                               "too short for a stability verdict (it would be undetermined); the "
                               "shortest duration_s that gives one is ") +
                       kShortest + " s\n");
  const auto ok = test::RunCli(std::string("validate scenarios/paper-sim/plane.json --only '*-hi' "
                                           "--set /task/duration_s=") +
                               kShortest);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.err, "");
}

// The number the warning names is the verdict's own: one tick shorter is undetermined, and
// its reason names it; at the number the run settles.
TEST(ShortRun, RunWarnsBeforeTheFirstTickAndTheVerdictAgrees) {
  const std::string out = test::TempDir("short-run");
  const double shortest = std::stod(kShortest);
  const std::string one_less = "3";
  const auto r = test::RunCli(
      "run scenarios/paper-sim/plane.json --only '*-hi' -q --no-key-frames "
      "--set /task/duration_s=" +
      one_less + " --out '" + out + "/a'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string warning =
      "forcebench: warning: scenarios/paper-sim/plane.json: run "
      "sim-slider-plane-hi: duration_s = 3 s is too short";
  EXPECT_EQ(r.err.rfind(warning, 0), 0u) << "the warning comes first: " << r.err;
  const json m = json::parse(test::ReadFile(out + "/a/sim-slider-plane-hi/metrics.json"));
  EXPECT_EQ(m["stability"]["verdict"], "undetermined");
  EXPECT_EQ(m["stability"]["reason"].get<std::string>(),
            std::string("the tracking window holds too little of the run to judge (0.248 s); a "
                        "verdict needs duration_s >= ") +
                kShortest + " s");
  EXPECT_TRUE(Has(r.err,
                  "forcebench: run sim-slider-plane-hi is undetermined: the tracking "
                  "window holds too little"))
      << r.err;
  const auto at = test::RunCli(
      "run scenarios/paper-sim/plane.json --only '*-hi' -q "
      "--no-key-frames --set /task/duration_s=" +
      std::string(kShortest) + " --out '" + out + "/b'");
  EXPECT_EQ(at.exit_code, 0) << at.err;
  EXPECT_EQ(at.err, "");
  const json mb = json::parse(test::ReadFile(out + "/b/sim-slider-plane-hi/metrics.json"));
  EXPECT_EQ(mb["stability"]["verdict"], "settled") << mb["stability"].dump();
  EXPECT_NEAR(mb["outcome"]["t_s"].get<double>() + 0.004, shortest, 1e-9);
}

// Every shipped scenario and example is long enough for a verdict (the suites' verdicts
// themselves are held by the gate's baselines).
TEST(ShortRun, EveryShippedScenarioIsLongEnough) {
  const auto r = test::RunCli(
      "validate scenarios/ examples/plugin_controller/plane.json "
      "--only 'sim-*' --only 'exp-*' --only 'plugin-slider-plane-hi'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(Has(r.err, "warning")) << r.err;
  EXPECT_TRUE(Has(r.out, "ok plugin-slider-plane-hi")) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 55) << r.out;
}

// --- CLI conventions -------------------------------------------------------------------------

TEST(CliConventions, DidYouMean) {
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {"rnu scenarios/paper-sim/plane.json", "unknown command \"rnu\" (did you mean run?)"},
      {"validate scenarios/paper-sim/plane.json --onyl '*-hi'",
       "validate: unknown option --onyl (did you mean --only?); see forcebench help validate"},
      {"validate scenarios/paper-sim/plane.json --set /task/durration_s=3",
       "/task/durration_s: unknown key (did you mean duration_s?); allowed keys here:"},
      {"validate scenarios/paper-sim/plane.json --set /control/controller/type=dahj",
       "unknown controller \"dahj\" (did you mean dahi?); registered: hi, ahi, dahi, pi"},
      {"validate scenarios/paper-sim/plane.json --only '*-hi' "
       "--set /control/controller/preset=paper-sin",
       "no preset \"paper-sin\" for controller \"hi\" (did you mean paper-sim?)"},
      {"check-controller dahj", "(did you mean dahi?); registered: hi, ahi, dahi, pi"},
  };
  for (const Case& c : cases) {
    const auto r = test::RunCli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_TRUE(Has(r.err, c.expect)) << c.args << "\n" << r.err;
    EXPECT_EQ(Lines(r.err), 1u) << r.err;
  }
}

TEST(CliConventions, UnknownControllerMentionsPlugin) {
  const auto r = test::RunCli("validate examples/plugin_controller/plane.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Has(r.err,
                  "unknown controller \"vd-admittance\"; registered: hi, ahi, dahi, pi (a "
                  "plugin's controllers are registered with --plugin FILE or "
                  "FORCEBENCH_PLUGINS)"))
      << r.err;
}

TEST(CliConventions, HelpVerbIsTheVerbsHelp) {
  const auto top = test::RunCli("--help");
  const auto help = test::RunCli("help");
  EXPECT_EQ(help.exit_code, 0) << help.err;
  EXPECT_EQ(help.out, top.out);
  EXPECT_TRUE(Has(help.out, "  help ")) << help.out;
  for (const std::string verb : {"run", "validate", "list", "sweep", "tune", "check", "compare",
                                 "baseline", "check-controller", "bench", "help"}) {
    const auto a = test::RunCli("help " + verb);
    const auto b = test::RunCli(verb + " --help");
    EXPECT_EQ(a.exit_code, 0) << verb << ": " << a.err;
    EXPECT_EQ(a.out, b.out) << verb;
    EXPECT_TRUE(Has(a.out, "Usage: ")) << a.out;
  }
  const auto bad = test::RunCli("help rnu");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Has(bad.err, "help: unknown command \"rnu\" (did you mean run?)")) << bad.err;
}

// Arguments say what they take; every verb that loads controllers takes --plugin.
TEST(CliConventions, ArgumentNamesAndPlugin) {
  for (const std::string verb :
       {"run", "validate", "list", "sweep", "tune", "check-controller", "bench"}) {
    const auto r = test::RunCli(verb + " --help");
    ASSERT_EQ(r.exit_code, 0) << verb;
    EXPECT_FALSE(Has(r.out, "TEXT")) << verb << "\n" << r.out;
    EXPECT_TRUE(Has(r.out, "--plugin PATH")) << verb << "\n" << r.out;
  }
  const auto run = test::RunCli("run --help");
  EXPECT_TRUE(Has(run.out, "Usage: " + test::CliPath() + " run [OPTIONS] SCENARIO...")) << run.out;
  EXPECT_TRUE(Has(run.out, "-o,--out DIR=results")) << run.out;
  EXPECT_TRUE(Has(run.out, "--only PATTERN")) << run.out;
  EXPECT_TRUE(Has(test::RunCli("sweep --help").out, "-j,--jobs N")) << "sweep";
  EXPECT_TRUE(Has(test::RunCli("check --help").out, "--baseline FILE")) << "check";
}

// CLI11's own errors in the project's one-line style, with the verb's help.
TEST(CliConventions, ParseErrorsAreOneLineWithTheVerbsHelp) {
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {"run scenarios/paper-sim/plane.json --outt x",
       "forcebench: error: run: unknown option --outt (did you mean --out?); see forcebench "
       "help run\n"},
      {"run", "forcebench: error: run: SCENARIO is required; see forcebench help run\n"},
      {"",
       "forcebench: error: give a command: run, validate, list, baseline, check, compare, "
       "sweep, check-controller, tune, bench, new, help; see forcebench help\n"},
      {"compare a b c",
       "forcebench: error: compare: unexpected argument \"c\"; see forcebench help compare\n"},
      // What is missing and what is misspelt: the misspelt option is named.
      {"run --outt x",
       "forcebench: error: run: unknown option --outt (did you mean --out?); see "
       "forcebench help run\n"},
      {"--versio",
       "forcebench: error: unknown option --versio (did you mean --version?); see forcebench "
       "help\n"},
      {"sweep x.json -j abc",
       "forcebench: error: sweep: --jobs: \"abc\" is not a valid value; see forcebench help "
       "sweep\n"},
  };
  for (const Case& c : cases) {
    const auto r = test::RunCli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err, c.expect) << c.args;
  }
}

// --markdown has one meaning, a Markdown report file (check); the references print with
// --reference.
TEST(CliConventions, ReferenceFlag) {
  for (const std::string verb : {"list", "sweep", "tune"}) {
    const auto r = test::RunCli(verb + " --reference");
    EXPECT_EQ(r.exit_code, 0) << verb << ": " << r.err;
    EXPECT_EQ(r.out.rfind("# ", 0), 0u) << verb;
    EXPECT_EQ(test::RunCli(verb + " --markdown").exit_code, 2) << verb;
  }
}

TEST(CliConventions, OnlyWithNoMatchListsTheRuns) {
  const auto r = test::RunCli("validate scenarios/paper-sim/plane.json --only 'sim-slider-*-hii'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "forcebench: error: --only \"sim-slider-*-hii\": no run matches; the runs are: "
            "sim-slider-plane-hi, sim-slider-plane-ahi-0.01, sim-slider-plane-ahi-0.05, "
            "sim-slider-plane-dahi-recip, sim-slider-plane-dahi-exp, sim-slider-plane-pi\n");
  // Many names: bounded.
  const auto many = test::RunCli("validate scenarios/ --only 'nothing'");
  EXPECT_EQ(many.exit_code, 2);
  EXPECT_TRUE(Has(many.err, ", sim-slider-plane-hi and 42 more\n") ||
              Has(many.err, " and 42 more\n"))
      << many.err;
  EXPECT_EQ(Lines(many.err), 1u) << many.err;
}

// --- run's summary.csv -----------------------------------------------------------------------

std::vector<std::vector<std::string>> Csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

TEST(RunSummary, SummaryCsvHasARowPerRunWithTheTablesColumns) {
  const std::string out = test::TempDir("summary-csv");
  const auto r = test::RunCli(
      "run scenarios/paper-sim/plane.json --only '*-hi' --only '*-pi' "
      "--only '*-ahi-0.05' -q --no-key-frames --set /task/duration_s=3.2 "
      "-o '" +
      out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = Csv(test::ReadFile(out + "/summary.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"run", "controller", "outcome", "stability", "overshoot_pct",
                                      "rise_time_s", "rmse_N", "max_abs_err_N",
                                      "sigma_approach_mean", "sigma_tracking_mean"}));
  const std::vector<std::string> runs = {"sim-slider-plane-hi", "sim-slider-plane-ahi-0.05",
                                         "sim-slider-plane-pi"};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), 10u) << i;
    EXPECT_EQ(row[0], runs[i]);
    const json m = json::parse(test::ReadFile(out + "/" + runs[i] + "/metrics.json"));
    EXPECT_EQ(row[2], m["outcome"]["status"]);
    EXPECT_EQ(row[3], m["stability"]["verdict"]);
    // %.10g of the metrics.json value: equal within its 10 significant digits.
    const double rmse = m["force_true"]["tracking"]["rmse_N"].get<double>();
    EXPECT_NEAR(std::stod(row[6]), rmse, 1e-9 * std::fabs(rmse));
    const double max_err = m["force_true"]["tracking"]["max_abs_err_N"].get<double>();
    EXPECT_NEAR(std::stod(row[7]), max_err, 1e-9 * std::fabs(max_err));
  }
  EXPECT_EQ(rows[2][1], "ahi(0.05)");
  EXPECT_NE(rows[2][9], "");  // AHI's mean σ while tracking
  EXPECT_EQ(rows[3][9], "");  // PI has no σ: empty, where the table shows "-"
}

TEST(RunSummary, ARunNamedLikeTheSummaryIsRefused) {
  const std::string dir = test::TempDir("summary-name");
  test::WriteFile(dir + "/s.json", R"({"schema_version": 1, "name": "summary.csv",
    "control": {"controller": {"type": "hi", "preset": "paper-sim"}},
    "task": {"duration_s": 0.2, "tracking_start_s": 0.1}})");
  const auto r = test::RunCli("run '" + dir + "/s.json' -o '" + dir + "/out'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Has(r.err, "a run named summary.csv would take the place of the summary file"))
      << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

// The progress line's clock: the first redraw, then one per interval, whatever the rate of
// calls in between.
TEST(RunSummary, ProgressRedrawsAtMostTenTimesASecond) {
  // Times and interval exact in binary, so that no redraw depends on rounding.
  Throttle t(0.125);
  int due = 0;
  for (int k = 0; k <= 1024; ++k) due += t.Due(k / 1024.0);  // 1025 calls over 1 s
  EXPECT_EQ(due, 9);                                         // at 0, 0.125, ..., 1 s
  Throttle slow(0.125);
  EXPECT_TRUE(slow.Due(0.0));
  EXPECT_FALSE(slow.Due(0.0625));
  EXPECT_TRUE(slow.Due(0.25));
  EXPECT_FALSE(slow.Due(0.3125));
  EXPECT_TRUE(slow.Due(0.375));
}

}  // namespace
}  // namespace fb
