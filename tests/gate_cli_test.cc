// forcebench baseline / check / compare through the CLI: exit codes, the table's last line,
// JUnit XML that parses with the table's counts, bad input by message, and the gate catching a
// perturbed controller loop on the committed paper-sim baseline.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "support/test_support.h"

namespace fb {
namespace {

using test::RunCli;

const std::string kData = "tests/data/gate";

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
      test::ReadFile(dir + "/s.md").rfind("## forcebench check: FAILED — 35 passed, 11 failed", 0),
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

TEST(GateCli, ComparePairsRunsByNameOrPrefix) {
  auto r = RunCli("compare " + kData + "/run1 " + kData + "/run2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| worse | 10 / 10.8 (-0.8, -7.41 %) | 0.1 / 0.1045 (-0.0045, -4.31 %) |"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.rfind("| run | overshoot % A / B (Δ, Δ %) | RMSE N A / B (Δ, Δ %) | max error N "
                        "A / B (Δ, Δ %) |\n|---|---|---|---|\n",
                        0),
            0u)
      << r.out;
  // run1's zero-equal pairs with run2's equal; null shows as null.
  r = RunCli("compare " + kData + "/run1 " + kData + "/run2 --prefix zero- '' --metric " +
             "/telemetry/sigma/tracking/mean");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "| run | `/telemetry/sigma/tracking/mean` zero / B (Δ, Δ %) |\n|---|---|\n"
            "| equal | 0 / 0.05 (-0.05, -100 %) |\n");
  r = RunCli("compare " + kData + "/run1 " + kData + "/run2 --prefix sim-arm- sim-slider-");
  EXPECT_EQ(r.exit_code, 2);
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

TEST(GateCli, HtmlShowsFiguresAndContactSheetsRelativeToTheReport) {
  const std::string dir = test::TempDir("gate-html");
  std::filesystem::create_directories(dir + "/res/equal/frames");
  std::filesystem::copy_file(test::SourceDir() + "/" + kData + "/run1/equal/metrics.json",
                             dir + "/res/equal/metrics.json");
  test::WriteFile(dir + "/res/equal/frames/contact_sheet.png", "png");
  test::WriteFile(dir + "/force.png", "png");
  const auto r =
      RunCli("check " + dir + "/res --baseline " + kData + "/baseline.json --only equal " +
             "--html " + dir + "/report/index.html --figure " + dir + "/force.png");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string h = test::ReadFile(dir + "/report/index.html");
  EXPECT_NE(h.find("<img src=\"../force.png\""), std::string::npos);
  EXPECT_NE(h.find("<img src=\"../res/equal/frames/contact_sheet.png\" alt=\"equal\""),
            std::string::npos);
  EXPECT_NE(h.find("passed: 4 passed, 0 failed"), std::string::npos);
}

// One more tick of sensor delay on the slider's plane runs: the committed baseline catches it,
// naming run and metric with the numbers, while the unperturbed runs pass.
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
  r = RunCli("check " + dir + "/late" + base + " --only 'sim-slider-plane-*' --brief --junit " +
             dir + "/j.xml");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(LastLine(r.out), "63 passed, 8 failed");
  // AHI 0.05 winds up for one more tick: 57.48 % -> 70.89 % overshoot, allowed +0.5 points.
  const std::string row =
      RowOf(r.out, "sim-slider-plane-ahi-0.05", "/force_true/contact/overshoot_pct");
  for (const char* s : {" 57.4794 ", " 70.8874 ", " +13.41 ", " +0.5 ", " FAIL "})
    EXPECT_NE(row.find(s), std::string::npos) << s << " in: " << row;
  EXPECT_EQ(JUnitCounts(dir + "/j.xml"), "71 8 0");
  // The plane runs only were simulated; without --only the other twelve are missing runs.
  r = RunCli("check " + dir + "/ok" + base + " --brief");
  EXPECT_EQ(LastLine(r.out), "71 passed, 12 failed");
}

}  // namespace
}  // namespace fb
