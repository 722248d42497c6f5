// forcebench baseline / check / compare through the CLI: exit codes, the table's last line,
// JUnit XML that parses with the table's counts, bad input by message, the gate catching a
// perturbed controller loop on the committed paper-sim baseline, runs made from other inputs
// (a scenario value, the model, the controller, a plugin renamed or rebuilt), and the HTML
// report as a folder of its own.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "support/test_support.h"

namespace fb {
namespace {

using test::RunCli;

const std::string kData = "tests/data/gate";
const std::string kOldBaselineWarning =
    "forcebench: warning: tests/data/gate/baseline.json: made before baselines recorded what "
    "produced each run (schema_version 1): a run made from another scenario, model or controller "
    "passes on matching numbers; refresh it with forcebench baseline RESULTS -o "
    "tests/data/gate/baseline.json --update\n";

std::string LastLine(const std::string& s) {
  std::string t = s;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  return t.substr(t.rfind('\n') + 1);
}

// The line of the table for run and metric ("" when absent).
std::string RowOf(const std::string& out, const std::string& run, const std::string& metric) {
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(run + " ", 0) == 0 && line.find(" " + metric + " ") != std::string::npos)
      return line;
  return "";
}

// "tests failures skipped" of a JUnit file, as python's xml.etree reads it (root and cases).
std::string JUnitCounts(const std::string& xml) {
  const std::string dir = test::TempDir("junit");
  test::WriteFile(dir + "/count.py",
                  "import sys, xml.etree.ElementTree as E\n"
                  "r = E.parse(sys.argv[1]).getroot()\n"
                  "c = r.findall('testsuite/testcase')\n"
                  "f = sum(1 for x in c if x.find('failure') is not None)\n"
                  "s = sum(1 for x in c if x.find('skipped') is not None)\n"
                  "assert (int(r.get('tests')), int(r.get('failures')), int(r.get('skipped'))) "
                  "== (len(c), f, s)\n"
                  "print(len(c), f, s)\n");
  const std::string cmd = "python3 " + dir + "/count.py " + xml + " > " + dir + "/out";
  if (std::system(cmd.c_str()) != 0) return "python3 could not parse " + xml;
  std::string out = test::ReadFile(dir + "/out");
  out.pop_back();
  return out;
}

TEST(GateCli, FixturePairFailsWithTheNumbersAndMatchingJUnit) {
  const std::string dir = test::TempDir("gate-cli");
  const auto r = RunCli("check " + kData + "/run2 --baseline " + kData + "/baseline.json --junit " +
                        dir + "/j.xml --markdown " + dir + "/s.md --html " + dir + "/r.html");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  // The fixture baseline predates inputs: read, with one line saying what it cannot see.
  EXPECT_EQ(r.err, kOldBaselineWarning);
  // 47 rows: 11 runs × (outcome + 3 metrics), v2's verdict, the missing run, the new run.
  EXPECT_EQ(LastLine(r.out), "35 passed, 11 failed");
  EXPECT_NE(r.out.find("2 improved beyond tolerance, 1 new run not in the baseline\n"),
            std::string::npos)
      << r.out;
  const std::string worse = RowOf(r.out, "worse", "/force_true/contact/overshoot_pct");
  for (const char* s : {" 10 ", " 10.8 ", " +0.8 ", " +8 % ", " +0.7 ", " FAIL "})
    EXPECT_NE(worse.find(s), std::string::npos) << s << " in: " << worse;
  EXPECT_NE(RowOf(r.out, "missing", "(run)").find("run missing from the results"),
            std::string::npos);
  EXPECT_NE(RowOf(r.out, "new", "(run)").find(" new "), std::string::npos);
  // JUnit: 35 + 11 + 1 skipped (the new run) = 47 test cases.
  EXPECT_EQ(JUnitCounts(dir + "/j.xml"), "47 11 1");
  EXPECT_EQ(
      test::ReadFile(dir + "/s.md").rfind("# forcebench check: FAILED — 35 passed, 11 failed", 0),
      0u);
  EXPECT_NE(test::ReadFile(dir + "/r.html").find("FAILED: 35 passed, 11 failed"),
            std::string::npos);

  const auto strict =
      RunCli("check " + kData + "/run2 --baseline " + kData + "/baseline.json --strict");
  EXPECT_EQ(LastLine(strict.out), "35 passed, 12 failed");
  const auto same = RunCli("check " + kData + "/run1 --baseline " + kData + "/baseline.json");
  EXPECT_EQ(same.exit_code, 0) << same.out;
  EXPECT_EQ(LastLine(same.out), "49 passed, 0 failed");
}

TEST(GateCli, BadInputExitsTwoNamingFileAndPointer) {
  const std::string dir = test::TempDir("gate-bad");
  auto r = RunCli("check " + kData + "/run1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "forcebench: error: check: give a --baseline FILE, a --claims FILE or both\n");
  r = RunCli("check " + kData + "/run1 --baseline " + dir + "/none.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + "/none.json"), std::string::npos) << r.err;
  test::WriteFile(dir + "/c.json",
                  "{\"schema_version\": 1, \"kind\": \"forcebench-claims\", \"suite\": \"x\",\n"
                  " \"metrics\": {\"o\": \"/force_true/contact/overshoot_pct\", \"o\": \"/x\"},\n"
                  " \"claims\": []}\n");
  r = RunCli("check " + kData + "/run1 --claims " + dir + "/c.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + "/c.json: /metrics/o: duplicate key"), std::string::npos) << r.err;
  r = RunCli("check " + dir + " --claims scenarios/paper-sim/claims.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "forcebench: error: " + dir + ": the folder holds no run folder with metrics.json\n");
}

TEST(GateCli, BaselineWritesRefusesToOverwriteAndUpdatePrintsChanges) {
  const std::string dir = test::TempDir("gate-baseline");
  const std::string f = dir + "/b.json";
  auto r = RunCli("baseline " + kData + "/run1 -o " + f);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Of the default metrics the fixture documents hold 4 (no measured force, one σ window).
  EXPECT_EQ(r.out, f + ": 12 runs, 4 metrics each\n");
  r = RunCli("baseline " + kData + "/run2 -o " + f);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "forcebench: error: " + f +
                       ": exists; pass --update to refresh the baseline on purpose\n");
  EXPECT_EQ(RunCli("check " + kData + "/run1 --baseline " + f).exit_code, 0);
  r = RunCli("baseline " + kData + "/run2 -o " + f + " --update --only 'w*'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("changed: worse /force_true/contact/overshoot_pct: 10.0 -> 10.8\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("changed: within /telemetry/sigma/tracking/mean: 0.05 -> 0.0509\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(LastLine(r.out), f + ": 12 runs, 8 changes");
  // The refreshed runs now pass; the others kept their values.
  r = RunCli("check " + kData + "/run2 --baseline " + f + " --only 'w*'");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(RunCli("check " + kData + "/run1 --baseline " + f + " --only 'equal'").exit_code, 0);
}

TEST(GateCli, CompareOldNewPrintsNewMinusOldInPercentOfOld) {
  // run1 is OLD, run2 NEW: worse's overshoot went 10 -> 10.8, Δ = +0.8 = +8 % of 10.
  auto r = RunCli("compare " + kData + "/run1 " + kData + "/run2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("| run | overshoot % run1 | overshoot % run2 | Δ run2 − run1 (% of run1) "
                        "| RMSE N run1 | RMSE N run2 | Δ run2 − run1 (% of run1) | max error N "
                        "run1 | max error N run2 | Δ run2 − run1 (% of run1) |\n"
                        "|---|---|---|---|---|---|---|---|---|---|\n",
                        0),
            0u)
      << r.out;
  EXPECT_NE(r.out.find("| worse | 10 | 10.8 | +0.8 (+8 %) | 0.1 | 0.1045 | +0.0045 (+4.5 %) |"),
            std::string::npos)
      << r.out;
  // The other way round, the signs and the reference of the percentage turn.
  r = RunCli("compare " + kData + "/run2 " + kData + "/run1");
  EXPECT_NE(r.out.find("| worse | 10.8 | 10 | -0.8 (-7.41 %) |"), std::string::npos) << r.out;
  // run1's zero-equal pairs with run2's equal; an OLD of 0 has no Δ %.
  r = RunCli("compare " + kData + "/run1 " + kData + "/run2 --prefix zero- '' --metric " +
             "/telemetry/sigma/tracking/mean");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "| run | `/telemetry/sigma/tracking/mean` run1 | `/telemetry/sigma/tracking/mean` run2 "
            "| Δ run2 − run1 (% of run1) |\n|---|---|---|---|\n"
            "| equal | 0 | 0.05 | +0.05 |\n");
  // One folder against itself: the prefixes name the sides.
  r = RunCli("compare " + kData + "/run1 " + kData + "/run1/ --prefix zero- '' --metric " +
             "/force_true/contact/overshoot_pct");
  EXPECT_EQ(
      r.out.rfind("| run | overshoot % zero | overshoot % run1 | Δ run1 − zero (% of zero) |", 0),
      0u)
      << r.out;
  r = RunCli("compare " + kData + "/run1 " + kData + "/run2 --prefix sim-arm- sim-slider-");
  EXPECT_EQ(r.exit_code, 2);
  r = RunCli("compare --help");
  EXPECT_NE(r.out.find("Δ = NEW − OLD"), std::string::npos) << r.out;
}

TEST(GateCli, SuiteFoldersKeepTheirClaimsOutOfRunAndList) {
  // validate expands a folder like run: claims.json beside the scenarios is not read as one.
  auto r = RunCli("validate scenarios/paper-sim/ scenarios/baselines/");
  EXPECT_EQ(r.exit_code, 2);  // the baselines folder holds no scenario at all
  EXPECT_EQ(r.err,
            "forcebench: error: scenarios/baselines/: the folder holds no .json scenario; it "
            "holds 3 files that are not scenarios: 3 baseline files (forcebench check "
            "--baseline)\n");
  r = RunCli("validate scenarios/paper-sim/ scenarios/arm-sim/ scenarios/paper-exp/");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = RunCli("list");
  // list shows them under their own kinds, not among the scenarios.
  const std::string scenarios = r.out.substr(0, r.out.find("\n\n"));
  EXPECT_EQ(scenarios.find("claims.json"), std::string::npos) << scenarios;
  EXPECT_EQ(scenarios.find("baseline.json"), std::string::npos) << scenarios;
  EXPECT_NE(scenarios.find("scenarios/paper-sim/plane.json"), std::string::npos) << scenarios;
}

// The src and href values of page that do not name a file inside dir (an absolute path, a URL,
// a path through .., or a file that is not there).
std::vector<std::string> LinksOutside(const std::string& dir, const std::string& page) {
  std::vector<std::string> bad;
  const std::regex link("(src|href)=\"([^\"]*)\"");
  for (std::sregex_iterator it(page.begin(), page.end(), link), end; it != end; ++it) {
    const std::string v = (*it)[2];
    const std::filesystem::path p(v);
    bool up = false;
    for (const auto& part : p) up = up || part == "..";
    if (v.empty() || p.is_absolute() || v.find(':') != std::string::npos || up ||
        !std::filesystem::is_regular_file(std::filesystem::path(dir) / p))
      bad.push_back(v);
  }
  return bad;
}

TEST(GateCli, HtmlReportIsAFolderOfItsOwnWithTheCheckedRunsSheetsFailedFirst) {
  namespace fs = std::filesystem;
  const std::string dir = test::TempDir("gate-html");
  for (const char* run : {"equal", "worse", "better"}) {
    const std::string to = dir + "/res/" + run;
    fs::create_directories(to + "/frames");
    for (const char* f : {"metrics.json", "scenario.resolved.json", "model.xml"})
      fs::copy_file(test::SourceDir() + "/" + kData + "/run2/" + run + "/" + f, to + "/" + f);
    // equal has only the full frame sequence's sheet, the others the key frames'.
    test::WriteFile(to + (std::string(run) == "equal" ? "/frames" : "") + "/contact_sheet.png",
                    std::string("png of ") + run);
  }
  test::WriteFile(dir + "/force.png", "png of force");
  const std::string check = "check " + dir + "/res --baseline " + kData +
                            "/baseline.json --only equal --only worse --figure " + dir +
                            "/force.png --html ";
  auto r = RunCli(check + dir + "/report");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;  // worse fails
  const std::string h = test::ReadFile(dir + "/report/index.html");
  EXPECT_NE(h.find("FAILED: 5 passed, 3 failed"), std::string::npos);
  EXPECT_NE(h.find("<img src=\"figures/force.png\" alt=\"force\">"), std::string::npos) << h;
  // The checked runs' sheets, the failed run first; better was not checked.
  const size_t worse = h.find("<img src=\"contact_sheets/worse.png\" alt=\"worse (FAIL)\">");
  const size_t equal = h.find("<img src=\"contact_sheets/equal.png\" alt=\"equal\">");
  EXPECT_NE(worse, std::string::npos) << h;
  EXPECT_NE(equal, std::string::npos) << h;
  EXPECT_LT(worse, equal);
  EXPECT_EQ(h.find("better.png"), std::string::npos);
  EXPECT_EQ(test::ReadFile(dir + "/report/contact_sheets/worse.png"), "png of worse");
  EXPECT_EQ(test::ReadFile(dir + "/report/contact_sheets/equal.png"), "png of equal");
  EXPECT_EQ(test::ReadFile(dir + "/report/figures/force.png"), "png of force");
  EXPECT_EQ(LinksOutside(dir + "/report", h), std::vector<std::string>{});
  // The folder alone is the report: moved away from the results, every image still resolves.
  fs::rename(dir + "/report", dir + "/artifact");
  fs::rename(dir + "/res", dir + "/res-elsewhere");
  EXPECT_EQ(LinksOutside(dir + "/artifact", h), std::vector<std::string>{});
  fs::rename(dir + "/res-elsewhere", dir + "/res");

  // A path ending in .html names the page; its folder takes the images.
  r = RunCli(check + dir + "/named/check.html");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const std::string named = test::ReadFile(dir + "/named/check.html");
  EXPECT_EQ(LinksOutside(dir + "/named", named), std::vector<std::string>{});
  EXPECT_EQ(test::ReadFile(dir + "/named/figures/force.png"), "png of force");
  // A figure already inside the report's folder is linked where it is, not copied.
  fs::create_directories(dir + "/inside");
  test::WriteFile(dir + "/inside/plot.png", "png of plot");
  r = RunCli("check " + dir + "/res --baseline " + kData + "/baseline.json --only equal --html " +
             dir + "/inside --figure " + dir + "/inside/plot.png");
  EXPECT_NE(test::ReadFile(dir + "/inside/index.html").find("<img src=\"plot.png\""),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/inside/figures"));
  // A missing figure is bad input, before anything is written.
  r = RunCli("check " + dir + "/res --baseline " + kData + "/baseline.json --html " + dir +
             "/none --figure " + dir + "/no.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "forcebench: error: --figure " + dir + "/no.png: no such file\n");
  EXPECT_FALSE(fs::exists(dir + "/none"));
}

// sha256sum's digest of a file.
std::string Sha256sum(const std::string& file) {
  const std::string out = test::TempDir("sha256sum") + "/out";
  if (std::system(("sha256sum '" + file + "' > '" + out + "'").c_str()) != 0) return "";
  return test::ReadFile(out).substr(0, 64);
}

// The slider's sine run with HI for 2 s (1 s of tracking), without key frames.
std::string ShortHiRun(const std::string& scenario, const std::string& out) {
  return "run " + scenario + " --only '*-hi' --set /task/duration_s=2 -q --no-key-frames --out " +
         out;
}

// The case from the CI tutorial's reader: a baseline of the sine runs, checked against the slope
// runs under the same names. Their metrics are better, so without inputs the check passed.
TEST(GateCli, ARunMadeFromAnotherScenarioFailsNamingTheValueThatChanged) {
  const std::string dir = test::TempDir("gate-scenario");
  ASSERT_EQ(RunCli(ShortHiRun("scenarios/paper-sim/sine.json", dir + "/sine")).exit_code, 0);
  auto r = RunCli("baseline " + dir + "/sine -o " + dir + "/b.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string base = " --baseline " + dir + "/b.json";
  r = RunCli("check " + dir + "/sine" + base);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.err, "");  // it records inputs: no warning
  ASSERT_EQ(RunCli(ShortHiRun("scenarios/paper-sim/slope.json --set /name=sim-slider-sine",
                              dir + "/slope"))
                .exit_code,
            0);
  r = RunCli("check " + dir + "/slope" + base + " --junit " + dir + "/j.xml");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  const std::string row = RowOf(r.out, "sim-slider-sine-hi", "(inputs)");
  EXPECT_NE(row.find(" recorded "), std::string::npos) << row;
  EXPECT_NE(row.find(" 2 changes "), std::string::npos) << row;
  EXPECT_NE(row.find(" input-changed  made from other inputs: /workpiece/profile: \"sine\" → "
                     "\"slope\"; model.xml: sha256 "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("1 run made from other inputs (fails without --allow-input-change)\n"),
            std::string::npos)
      << r.out;
  const std::string failed = LastLine(r.out);
  // Allowed: the row stays, and only the metrics decide.
  r = RunCli("check " + dir + "/slope" + base + " --allow-input-change");
  EXPECT_NE(RowOf(r.out, "sim-slider-sine-hi", "(inputs)").find(" input-changed "),
            std::string::npos);
  EXPECT_NE(r.out.find("1 run made from other inputs (allowed)\n"), std::string::npos) << r.out;
  EXPECT_NE(LastLine(r.out), failed);
  // Accepted on purpose: --update records the new inputs and says which.
  r = RunCli("baseline " + dir + "/slope -o " + dir + "/b.json --update");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("changed: sim-slider-sine-hi input /workpiece/profile: \"sine\" → "
                       "\"slope\"\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(RunCli("check " + dir + "/slope" + base).exit_code, 0);
}

TEST(GateCli, AnotherModelOrControllerOrAMissingFileIsAnInputChange) {
  namespace fs = std::filesystem;
  const std::string dir = test::TempDir("gate-model");
  const std::string run = "/sim-slider-sine-hi";
  ASSERT_EQ(RunCli(ShortHiRun("scenarios/paper-sim/sine.json", dir + "/sine")).exit_code, 0);
  ASSERT_EQ(RunCli("baseline " + dir + "/sine -o " + dir + "/b.json").exit_code, 0);
  const std::string base = " --baseline " + dir + "/b.json";
  // The same scenario and numbers from another model.xml, as another forcebench might write it.
  fs::copy(dir + "/sine", dir + "/model", fs::copy_options::recursive);
  const std::string old_model = Sha256sum(dir + "/sine" + run + "/model.xml");
  { std::ofstream(dir + "/model" + run + "/model.xml", std::ios::app) << "<!-- edited -->\n"; }
  const std::string new_model = Sha256sum(dir + "/model" + run + "/model.xml");
  auto r = RunCli("check " + dir + "/model" + base + " --brief");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("made from other inputs: model.xml: sha256 " + old_model.substr(0, 12) +
                       "… → " + new_model.substr(0, 12) + "…\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(LastLine(r.out).substr(LastLine(r.out).find(", ")), ", 1 failed");
  // The controller: DAHI exp in the HI run's place.
  ASSERT_EQ(RunCli(ShortHiRun("scenarios/paper-sim/sine.json --set '/variants/0/control/"
                              "controller={\"type\":\"dahi\",\"preset\":\"paper-sim\","
                              "\"mode\":\"exp\"}'",
                              dir + "/dahi"))
                .exit_code,
            0);
  r = RunCli("check " + dir + "/dahi" + base + " --brief");
  EXPECT_EQ(r.exit_code, 1);
  const std::string row = RowOf(r.out, "sim-slider-sine-hi", "(inputs)");
  for (const char* s :
       {"/control/controller/type: \"hi\" → \"dahi\"", "/control/controller/mode: (none) → \"exp\"",
        "controller type: \"hi\" → \"dahi\""})
    EXPECT_NE(row.find(s), std::string::npos) << s << " in: " << row;
  // A run folder without its scenario.resolved.json cannot pass for the recorded one...
  fs::copy(dir + "/sine", dir + "/bare", fs::copy_options::recursive);
  fs::remove(dir + "/bare" + run + "/scenario.resolved.json");
  r = RunCli("check " + dir + "/bare" + base + " --brief");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("made from other inputs: scenario.resolved.json: sha256 "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("… → (none)\n"), std::string::npos) << r.out;
  // ...and baseline refuses to record it.
  r = RunCli("baseline " + dir + "/bare -o " + dir + "/x.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "forcebench: error: " + dir + "/bare" + run +
                       ": no scenario.resolved.json beside metrics.json; a baseline records what "
                       "produced each run (the folder forcebench run writes holds it)\n");
  EXPECT_FALSE(fs::exists(dir + "/x.json"));
}

// The example plugin under its own name, under another, and rebuilt with one more source file:
// the controller and the scenario are the same, the plugin's file or bytes are not.
TEST(GateCli, APluginRenamedOrRebuiltIsAnInputChange) {
  namespace fs = std::filesystem;
  const std::string dir = test::TempDir("gate-plugin");
  for (const char* d : {"/a", "/b", "/c"}) fs::create_directories(dir + d);
  const std::string a = dir + "/a/libvd_admittance.so", b = dir + "/b/libvd_admittance.so",
                    c = dir + "/c/libvd_other.so";
  fs::copy_file(FB_EXAMPLE_PLUGIN, a);
  fs::copy_file(FB_EXAMPLE_PLUGIN_REBUILT, b);
  fs::copy_file(FB_EXAMPLE_PLUGIN, c);
  ASSERT_NE(Sha256sum(a), Sha256sum(b));
  auto run = [&](const std::string& plugin, const std::string& out) {
    return RunCli(
               "run examples/plugin_controller/plane.json --only '*-vd-admittance' --set "
               "/task/duration_s=1.5 -q --no-key-frames --plugin " +
               plugin + " --out " + dir + out)
        .exit_code;
  };
  ASSERT_EQ(run(a, "/ra"), 0);
  // metrics.json names the plugin and its bytes, as sha256sum digests them.
  const nlohmann::json m = nlohmann::json::parse(
      test::ReadFile(dir + "/ra/plugin-slider-plane-vd-admittance/metrics.json"));
  EXPECT_EQ(m["controller"]["plugin"], fs::canonical(a).string());
  EXPECT_EQ(m["controller"]["plugin_sha256"], Sha256sum(a));
  ASSERT_EQ(RunCli("baseline " + dir + "/ra -o " + dir + "/b.json").exit_code, 0);
  const std::string base = " --baseline " + dir + "/b.json --brief";
  EXPECT_EQ(RunCli("check " + dir + "/ra" + base).exit_code, 0);

  ASSERT_EQ(run(b, "/rb"), 0);
  auto r = RunCli("check " + dir + "/rb" + base);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("made from other inputs: controller plugin sha256: " +
                       Sha256sum(a).substr(0, 12) + "… → " + Sha256sum(b).substr(0, 12) + "…\n"),
            std::string::npos)
      << r.out;
  ASSERT_EQ(run(c, "/rc"), 0);
  r = RunCli("check " + dir + "/rc" + base);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("made from other inputs: controller plugin: \"libvd_admittance.so\" → "
                       "\"libvd_other.so\"\n"),
            std::string::npos)
      << r.out;
  // Meant: the same numbers pass once the change is allowed.
  EXPECT_EQ(RunCli("check " + dir + "/rc" + base + " --allow-input-change").exit_code, 0);
}

// One more tick of sensor delay on the slider's plane runs: the committed baseline catches it as
// a changed input, and, allowed, by its metrics, naming run and metric with the numbers, while
// the unperturbed runs pass.
TEST(GateCli, PerturbedControlLoopFailsTheCommittedBaseline) {
  const std::string dir = test::TempDir("gate-perturb");
  const std::string base = " --baseline scenarios/baselines/paper-sim.baseline.json";
  ASSERT_EQ(RunCli("run scenarios/paper-sim/plane.json -q --out " + dir + "/ok").exit_code, 0);
  auto r = RunCli("check " + dir + "/ok" + base + " --only 'sim-slider-plane-*'");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  // 5 runs × (outcome + 11 metrics) and PI's outcome + 10 (it has no σ)
  EXPECT_EQ(LastLine(r.out), "71 passed, 0 failed");

  ASSERT_EQ(RunCli("run scenarios/paper-sim/plane.json -q --set /sensor/delay_ticks=1 --out " +
                   dir + "/late")
                .exit_code,
            0);
  r = RunCli("check " + dir + "/late" + base + " --only 'sim-slider-plane-*' --brief");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(LastLine(r.out), "63 passed, 14 failed");  // and the 6 runs' inputs
  EXPECT_NE(RowOf(r.out, "sim-slider-plane-hi", "(inputs)")
                .find(" input-changed  made from other inputs: /sensor/delay_ticks: 0 → 1"),
            std::string::npos)
      << r.out;
  r = RunCli("check " + dir + "/late" + base +
             " --only 'sim-slider-plane-*' --brief --allow-input-change --junit " + dir + "/j.xml");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(LastLine(r.out), "69 passed, 8 failed");
  // AHI 0.05 winds up for one more tick: 57.48 % -> 70.89 % overshoot, allowed +0.5 points.
  const std::string row =
      RowOf(r.out, "sim-slider-plane-ahi-0.05", "/force_true/contact/overshoot_pct");
  for (const char* s : {" 57.4794 ", " 70.8874 ", " +13.41 ", " +0.5 ", " FAIL "})
    EXPECT_NE(row.find(s), std::string::npos) << s << " in: " << row;
  EXPECT_EQ(JUnitCounts(dir + "/j.xml"), "77 8 0");
  // The plane runs only were simulated; without --only the other twelve are missing runs.
  r = RunCli("check " + dir + "/ok" + base + " --brief");
  EXPECT_EQ(LastLine(r.out), "71 passed, 12 failed");
}

}  // namespace
}  // namespace fb
