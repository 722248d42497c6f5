// SIGINT and SIGTERM during a run or a sweep: one line, exit 128 + signal, nothing that looks
// complete; a stopped sweep resumes to the summary of a straight run.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "support/test_support.h"

namespace fb {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Two 50 s runs on the tape (each seconds of wall time); the signal comes once the first is
// complete, so during the second. It goes to forcebench and then to its process group, which
// holds forcebench, as timeout and a terminal send it: one request delivered twice, which must
// still stop the run with its one line.
test::CliResult RunAndSignal(int signal, const std::string& out) {
  test::BackgroundCli run(
      "run scenarios/paper-exp/clamped.json --only '*-hi' --only '*-pi' -q "
      "--out '" +
      out + "'");
  EXPECT_TRUE(run.WaitFor([&] { return fs::exists(out + "/exp-clamped-hi/metrics.json"); }))
      << "the first run did not complete";
  kill(run.pid(), signal);
  kill(-run.pid(), signal);
  return run.Wait();
}

TEST(Signals, TermStopsTheRunWithOneLineAndNoResult) {
  const std::string out = test::TempDir("sigterm");
  const test::CliResult r = RunAndSignal(SIGTERM, out);
  EXPECT_EQ(r.exit_code, 143) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("forcebench: interrupted by SIGTERM during run exp-clamped-pi"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(out + "/exp-clamped-hi/metrics.json"));
  EXPECT_FALSE(fs::exists(out + "/exp-clamped-pi/metrics.json"));
  fs::remove_all(out);
}

TEST(Signals, IntStopsTheRunWithExit130) {
  const std::string out = test::TempDir("sigint");
  const test::CliResult r = RunAndSignal(SIGINT, out);
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted by SIGINT during run exp-clamped-pi"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out + "/exp-clamped-pi/metrics.json"));
  fs::remove_all(out);
}

// A sweep of 6 tape runs of 10 s (each a second or more of wall time) at -j 2.
std::string WriteTapeSweep(const std::string& dir) {
  const json j = {
      {"schema_version", 1},
      {"name", "tape"},
      {"base",
       {{{"file", test::SourceDir() + "/scenarios/paper-exp/clamped.json"}, {"only", {"*-hi"}}}}},
      {"set", {{"/task/duration_s", 10}, {"/task/tracking_start_s", 8}}},
      {"axes", json::array({{{"pointer", "/seed"}, {"values", {1, 2, 3, 4, 5, 6}}}})},
      {"metrics", {{{"name", "rmse_N"}, {"pointer", "/force_true/tracking/rmse_N"}}}},
      {"objectives", {{{"metric", "rmse_N"}}}}};
  test::WriteFile(dir + "/tape.json", j.dump(2));
  return dir + "/tape.json";
}

std::string SweepArgs(const std::string& sweep, const std::string& out) {
  return "sweep '" + sweep + "' -j 2 -q --out '" + out + "'";
}

size_t CompleteRuns(const std::string& runs) {
  size_t n = 0;
  std::error_code ec;
  for (fs::directory_iterator it(runs, ec), end; !ec && it != end; it.increment(ec))
    if (fs::exists(it->path() / "metrics.json")) ++n;
  return n;
}

size_t Entries(const std::string& dir) {
  size_t n = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) ++n;
  return n;
}

TEST(Signals, SweepStopsOnTermAndResumesToTheStraightSummary) {
  const std::string dir = test::TempDir("sweep-term");
  const std::string sweep = WriteTapeSweep(dir);
  const auto straight = test::RunCli("sweep '" + sweep + "' -j 2 -q --out '" + dir + "/straight'");
  ASSERT_EQ(straight.exit_code, 0) << straight.err;

  // SIGTERM to the sweep process alone (not its workers) once one task is complete.
  test::BackgroundCli sw(SweepArgs(sweep, dir + "/stopped"));
  const std::string runs = dir + "/stopped/tape/runs";
  ASSERT_TRUE(sw.WaitFor([&] { return CompleteRuns(runs) >= 1; }));
  ASSERT_EQ(kill(sw.pid(), SIGTERM), 0);
  const test::CliResult b = sw.Wait();
  EXPECT_EQ(b.exit_code, 143) << b.err;
  EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
  EXPECT_EQ(b.err.rfind("forcebench: sweep tape interrupted by SIGTERM: ", 0), 0u) << b.err;
  EXPECT_NE(b.err.find("run the same command again to complete it"), std::string::npos) << b.err;
  const size_t done = CompleteRuns(runs);
  ASSERT_GE(done, 1u);
  ASSERT_LT(done, 6u) << "the sweep finished before the signal";
  // An interrupted task left nothing that looks like a result, nor a failure record.
  for (const auto& e : fs::directory_iterator(runs)) {
    EXPECT_FALSE(fs::exists(e.path() / "failure.json")) << e.path();
    if (!fs::exists(e.path() / "metrics.json")) {
      EXPECT_FALSE(fs::exists(e.path() / "timeseries.csv")) << e.path();
    }
  }
  EXPECT_FALSE(fs::exists(dir + "/stopped/tape/summary.csv"));
  EXPECT_NE(test::ReadFile(dir + "/stopped/tape/sweep.log").find("interrupted"), std::string::npos);

  // The same command again completes it: the summary of a straight run, byte for byte.
  const auto resumed = test::RunCli("sweep '" + sweep + "' -j 2 --out '" + dir + "/stopped'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("6 tasks: " + std::to_string(6 - done) + " run, " +
                             std::to_string(done) + " reused"),
            std::string::npos)
      << resumed.out;
  EXPECT_EQ(test::ReadFile(dir + "/stopped/tape/summary.csv"),
            test::ReadFile(dir + "/straight/tape/summary.csv"));
  fs::remove_all(dir);
}

TEST(Signals, SweepStopsOnIntWithExit130AndNoWorkerGoesOn) {
  const std::string dir = test::TempDir("sweep-int");
  const std::string sweep = WriteTapeSweep(dir);
  test::BackgroundCli sw(SweepArgs(sweep, dir + "/out"));
  const std::string runs = dir + "/out/tape/runs";
  // Both workers running (their task folders exist), then SIGINT twice, 0.4 s apart (a repeat
  // within 0.25 s is the same request): whichever ends the sweep (the first at the workers'
  // tick boundary, the second at once, killing them), no worker goes on.
  ASSERT_TRUE(sw.WaitFor([&] { return Entries(runs) >= 2; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(kill(sw.pid(), SIGINT), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  kill(sw.pid(), SIGINT);  // the sweep may have ended already
  const test::CliResult b = sw.Wait();
  EXPECT_EQ(b.exit_code, 130) << b.err;
  const size_t done = CompleteRuns(runs);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(CompleteRuns(runs), done) << "a worker went on after the sweep ended";
  EXPECT_FALSE(fs::exists(dir + "/out/tape/summary.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fb
