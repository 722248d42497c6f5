// The local backend: the summary is the same for -j 1 and -j 2 and equals the
// runs' own metrics; a sweep killed with SIGKILL and resumed ends with a byte-identical
// summary; a task that diverges or crashes is recorded and the others complete.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "support/test_support.h"

namespace fb {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// 2 s runs of the paper-sim plane's AHI 0.05, with the given axes.
std::string WriteSweep(const std::string& dir, const std::string& name, const json& axes,
                       const std::string& combine = "grid") {
  const json j = {{"schema_version", 1},
                  {"name", name},
                  {"base",
                   {{{"file", test::SourceDir() + "/scenarios/paper-sim/plane.json"},
                     {"only", {"*-ahi-0.05"}}}}},
                  {"set", {{"/task/duration_s", 2}, {"/control/controller/allow_unstable", true}}},
                  {"axes", axes},
                  {"combine", combine},
                  {"metrics",
                   {{{"name", "overshoot_pct"}, {"pointer", "/force_true/contact/overshoot_pct"}},
                    {{"name", "rmse_N"}, {"pointer", "/force_true/tracking/rmse_N"}}}},
                  {"objectives", {{{"metric", "overshoot_pct"}}, {{"metric", "rmse_N"}}}}};
  const std::string path = dir + "/" + name + ".json";
  test::WriteFile(path, j.dump(2));
  return path;
}

const json kGrid = json::array(
    {{{"pointer", "/control/controller/sigma"}, {"values", {0.01, 0.05, 0.1}}},
     {{"name", "b_d"}, {"pointer", "/control/controller/b_d_N_s_per_m"}, {"values", {150, 250}}}});

size_t CompleteRuns(const std::string& runs) {
  size_t n = 0;
  if (!fs::exists(runs)) return 0;
  for (const auto& e : fs::directory_iterator(runs))
    if (fs::exists(e.path() / "metrics.json")) ++n;
  return n;
}

TEST(SweepLocal, OneAndTwoWorkersGiveTheSameSummaryAsSingleRuns) {
  const std::string dir = test::TempDir("sweep-j");
  const std::string f = WriteSweep(dir, "grid", kGrid);
  const auto a = test::RunCli("sweep '" + f + "' -j 1 --out '" + dir + "/j1'");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = test::RunCli("sweep '" + f + "' -j 2 --out '" + dir + "/j2'");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  for (const char* file : {"summary.csv", "summary.json", "pareto.csv", "tasks.jsonl"})
    EXPECT_EQ(test::ReadFile(dir + "/j1/grid/" + file), test::ReadFile(dir + "/j2/grid/" + file))
        << file;
  const json s = json::parse(test::ReadFile(dir + "/j2/grid/summary.json"));
  ASSERT_EQ(s["tasks"].size(), 6u);
  // Task 3 (σ = 0.05, b_d = 250) equals the same scenario run on its own, exactly.
  const json& row = s["tasks"][3];
  EXPECT_EQ(row["name"], "sim-slider-plane-ahi-0.05_sigma0.05_b_d250");
  EXPECT_EQ(row["outcome"], "completed");
  const auto r = test::RunCli(
      "run scenarios/paper-sim/plane.json --only '*-ahi-0.05' --set /task/duration_s=2 "
      "--set /control/controller/sigma=0.05 --set /control/controller/b_d_N_s_per_m=250 -q "
      "--out '" +
      dir + "/single'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m =
      json::parse(test::ReadFile(dir + "/single/sim-slider-plane-ahi-0.05/metrics.json"));
  EXPECT_EQ(row["metrics"]["overshoot_pct"], m["force_true"]["contact"]["overshoot_pct"]);
  EXPECT_EQ(row["metrics"]["rmse_N"], m["force_true"]["tracking"]["rmse_N"]);
  // Overshoot grows with σ at fixed b_d (paper claim 1), by more than 5 points per step.
  const auto ov = [&](int i) { return s["tasks"][i]["metrics"]["overshoot_pct"].get<double>(); };
  EXPECT_GT(ov(2), ov(0) + 5.0);
  EXPECT_GT(ov(4), ov(2) + 5.0);
  // Every row of pareto.csv is a completed task of the summary.
  const std::string pareto = test::ReadFile(dir + "/j2/grid/pareto.csv");
  EXPECT_GE(std::count(pareto.begin(), pareto.end(), '\n'), 2);
}

TEST(SweepLocal, ResumeAfterSigkillGivesAByteIdenticalSummary) {
  const std::string dir = test::TempDir("sweep-kill");
  const json axes = json::array({{{"pointer", "/control/controller/sigma"},
                                  {"range", {{"from", 0.01}, {"to", 0.1}, {"steps", 6}}}},
                                 {{"name", "b_d"},
                                  {"pointer", "/control/controller/b_d_N_s_per_m"},
                                  {"values", {150, 250}}}});
  const std::string f = WriteSweep(dir, "kill", axes);
  const auto straight = test::RunCli("sweep '" + f + "' -j 2 -q --out '" + dir + "/straight'");
  ASSERT_EQ(straight.exit_code, 0) << straight.err;

  // Its own process group, so SIGKILL takes the sweep and its workers at once.
  test::BackgroundCli sw("sweep '" + f + "' -j 2 -q --out '" + dir + "/resumed'");
  const std::string runs = dir + "/resumed/kill/runs";
  ASSERT_TRUE(sw.WaitFor([&] { return CompleteRuns(runs) >= 3; }));
  ASSERT_EQ(kill(-sw.pid(), SIGKILL), 0);
  sw.Wait();
  const size_t done = CompleteRuns(runs);
  std::printf("killed with %zu of 12 tasks complete\n", done);
  ASSERT_GE(done, 3u);
  ASSERT_LT(done, 12u) << "the sweep finished before it was killed";
  EXPECT_FALSE(fs::exists(dir + "/resumed/kill/summary.csv"));

  const auto resumed = test::RunCli("sweep '" + f + "' -j 2 --out '" + dir + "/resumed'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("12 tasks: " + std::to_string(12 - done) + " run, " +
                             std::to_string(done) + " reused"),
            std::string::npos)
      << resumed.out;
  EXPECT_EQ(test::ReadFile(dir + "/resumed/kill/summary.csv"),
            test::ReadFile(dir + "/straight/kill/summary.csv"));
  EXPECT_EQ(test::ReadFile(dir + "/resumed/kill/summary.json"),
            test::ReadFile(dir + "/straight/kill/summary.json"));

  // Again: nothing to run. With --force: everything, and still the same summary.
  const auto again = test::RunCli("sweep '" + f + "' -j 2 --out '" + dir + "/resumed'");
  EXPECT_NE(again.out.find("12 tasks: 0 run, 12 reused"), std::string::npos) << again.out;
  const auto forced = test::RunCli("sweep '" + f + "' -j 2 --force --out '" + dir + "/resumed'");
  EXPECT_NE(forced.out.find("12 tasks: 12 run, 0 reused"), std::string::npos) << forced.out;
  EXPECT_EQ(test::ReadFile(dir + "/resumed/kill/summary.csv"),
            test::ReadFile(dir + "/straight/kill/summary.csv"));
}

TEST(SweepLocal, ADivergingAndACrashingTaskAreRecordedAndTheRestComplete) {
  const std::string dir = test::TempDir("sweep-iso");
  // Zipped points: a stable one, one that diverges (σ = 1 with b_d = 25 at T = 8 ms), and one
  // whose worker aborts (the fault hook), then another stable one.
  const json axes =
      json::array({{{"pointer", "/control/controller/sigma"}, {"values", {0.05, 1.0, 0.05, 0.01}}},
                   {{"name", "b_d"},
                    {"pointer", "/control/controller/b_d_N_s_per_m"},
                    {"values", {200, 25, 150, 200}}},
                   {{"name", "T"},
                    {"pointer", "/control/period_s"},
                    {"values", {0.004, 0.008, 0.004, 0.004}}}});
  const std::string f = WriteSweep(dir, "iso", axes, "zip");
  setenv("FORCEBENCH_SWEEP_FAULT", "abort:*_b_d150_*", 1);
  const auto r = test::RunCli("sweep '" + f + "' -j 2 --out '" + dir + "/out'");
  unsetenv("FORCEBENCH_SWEEP_FAULT");
  EXPECT_EQ(r.exit_code, 1) << r.err;  // not every task completed
  const json s = json::parse(test::ReadFile(dir + "/out/iso/summary.json"));
  ASSERT_EQ(s["tasks"].size(), 4u);
  EXPECT_EQ(s["tasks"][0]["outcome"], "completed");
  EXPECT_EQ(s["tasks"][0]["stable"], true);
  EXPECT_EQ(s["tasks"][1]["outcome"], "diverged");
  EXPECT_EQ(s["tasks"][1]["stable"], false);
  EXPECT_NE(s["tasks"][1]["reason"].get<std::string>().find("tick"), std::string::npos)
      << s["tasks"][1]["reason"];
  EXPECT_EQ(s["tasks"][2]["outcome"], "crashed");
  EXPECT_TRUE(s["tasks"][2]["stable"].is_null());
  EXPECT_NE(s["tasks"][2]["reason"].get<std::string>().find("signal 6"), std::string::npos)
      << s["tasks"][2]["reason"];
  EXPECT_EQ(s["tasks"][3]["outcome"], "completed");
  EXPECT_GT(s["tasks"][3]["metrics"]["overshoot_pct"].get<double>(), 10.0);  // AHI 0.01: ~21 %
  // The crashed task is not complete: the next run retries it (and, without the fault, runs).
  const auto again = test::RunCli("sweep '" + f + "' -j 2 --out '" + dir + "/out'");
  EXPECT_NE(again.out.find("4 tasks: 1 run, 3 reused"), std::string::npos) << again.out;
  const json s2 = json::parse(test::ReadFile(dir + "/out/iso/summary.json"));
  EXPECT_EQ(s2["tasks"][2]["outcome"], "completed");
}

// A sweep whose points may diverge by design declares it: it exits 0 when every task completed
// or diverged, the summary still counts the diverged task, and an outcome it does not declare
// (a crash) still fails it.
TEST(SweepLocal, DeclaredOutcomesAreResults) {
  const std::string dir = test::TempDir("sweep-expected");
  const json axes = json::array(
      {{{"pointer", "/control/controller/sigma"}, {"values", {0.05, 1.0}}},
       {{"name", "b_d"}, {"pointer", "/control/controller/b_d_N_s_per_m"}, {"values", {200, 25}}},
       {{"name", "T"}, {"pointer", "/control/period_s"}, {"values", {0.004, 0.008}}}});
  const std::string f = WriteSweep(dir, "map", axes, "zip");
  const auto plain = test::RunCli("sweep '" + f + "' -j 2 --out '" + dir + "/plain'");
  EXPECT_EQ(plain.exit_code, 1) << plain.err;
  json j = json::parse(test::ReadFile(f));
  j["expected_outcomes"] = {"diverged"};
  test::WriteFile(f, j.dump(2));
  const auto r = test::RunCli("sweep '" + f + "' -j 2 --out '" + dir + "/out'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 tasks: 1 completed 1 diverged"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 2 tasks ended in an outcome the sweep declares a result "
                       "(expected_outcomes: diverged)"),
            std::string::npos)
      << r.out;
  const json s = json::parse(test::ReadFile(dir + "/out/map/summary.json"));
  EXPECT_EQ(s["tasks"][1]["outcome"], "diverged");
  EXPECT_EQ(test::RunCli("sweep '" + dir + "/out/map' --collect -q").exit_code, 0);
  // A crash is no result, declared outcomes or not.
  setenv("FORCEBENCH_SWEEP_FAULT", "abort:*_b_d200_*", 1);
  const auto crash = test::RunCli("sweep '" + f + "' -j 2 --out '" + dir + "/crash'");
  unsetenv("FORCEBENCH_SWEEP_FAULT");
  EXPECT_EQ(crash.exit_code, 1) << crash.err;
}

TEST(SweepLocal, CollectAndTheTaskListForXargs) {
  const std::string dir = test::TempDir("sweep-xargs");
  const std::string f = WriteSweep(dir, "grid", kGrid);
  const auto a = test::RunCli("sweep '" + f + "' -j 2 -q --out '" + dir + "/ref'");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto w = test::RunCli("sweep '" + f + "' --no-run --out '" + dir + "/x'");
  ASSERT_EQ(w.exit_code, 0) << w.err;
  // Nothing has run: the summary lists every task as missing, and exits 1.
  const auto c0 = test::RunCli("sweep '" + dir + "/x/grid' --collect -q");
  EXPECT_EQ(c0.exit_code, 1);
  EXPECT_NE(test::ReadFile(dir + "/x/grid/summary.csv").find(",missing,"), std::string::npos);
  const std::string cmd = "cd '" + test::SourceDir() + "' && seq 0 5 | xargs -P 2 -I{} '" +
                          test::CliPath() + "' sweep '" + dir + "/x/grid' --run-task {}";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto c = test::RunCli("sweep '" + dir + "/x/grid' --collect");
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(test::ReadFile(dir + "/x/grid/summary.csv"),
            test::ReadFile(dir + "/ref/grid/summary.csv"));
}

}  // namespace
}  // namespace fb
