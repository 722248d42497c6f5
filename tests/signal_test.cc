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

// A 50 s run on the tape takes seconds of wall time; the signal comes after 1.5 s. timeout
// sends it to forcebench and then to its process group, which holds forcebench: one request
// delivered twice, which must still stop the run with its one line.
test::CliResult RunAndSignal(const std::string& signal, const std::string& out) {
  return test::RunCli("run scenarios/paper-exp/clamped.json --only '*-hi' -q --out '" + out + "'",
                      "timeout --preserve-status -s " + signal + " 1.5");
}

TEST(Signals, TermStopsTheRunWithOneLineAndNoResult) {
  const std::string out = test::TempDir("sigterm");
  const test::CliResult r = RunAndSignal("TERM", out);
  EXPECT_EQ(r.exit_code, 143) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("forcebench: interrupted by SIGTERM during run exp-clamped-hi"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out + "/exp-clamped-hi/metrics.json"));
  fs::remove_all(out);
}

TEST(Signals, IntStopsTheRunWithExit130) {
  const std::string out = test::TempDir("sigint");
  const test::CliResult r = RunAndSignal("INT", out);
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted by SIGINT"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out + "/exp-clamped-hi/metrics.json"));
  fs::remove_all(out);
}

// A sweep of 6 tape runs of 10 s (each a second or more of wall time) at -j 2, as a background
// process: its pid, and its exit code and streams once it ends.
struct Background {
  std::string dir;
  pid_t pid = 0;
  int exit_code = -1;
  std::string err;
};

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

Background StartSweep(const std::string& sweep, const std::string& out, const std::string& tag) {
  Background b;
  b.dir = test::TempDir(tag);
  const std::string cmd = "cd '" + test::SourceDir() + "' && ( sh -c 'echo $$ >\"" + b.dir +
                          "/pid\"; exec \"" + test::CliPath() + "\" sweep \"" + sweep +
                          "\" -j 2 -q --out \"" + out + "\"' >\"" + b.dir + "/out\" 2>\"" + b.dir +
                          "/err\" </dev/null; echo $? >\"" + b.dir + "/rc\" ) &";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  for (int i = 0; i < 1000 && !fs::exists(b.dir + "/pid"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  b.pid = std::stoi(test::ReadFile(b.dir + "/pid"));
  return b;
}

void Wait(Background* b) {
  for (int i = 0; i < 60000 && !fs::exists(b->dir + "/rc"); ++i)  // at most 10 min
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  b->exit_code = std::stoi(test::ReadFile(b->dir + "/rc"));
  b->err = test::ReadFile(b->dir + "/err");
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

// Until n tasks are complete, or the sweep has ended.
void WaitForCompleteRuns(const Background& b, const std::string& runs, size_t n) {
  for (int i = 0; i < 30000 && CompleteRuns(runs) < n && !fs::exists(b.dir + "/rc");
       ++i)  // at most 5 min
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

TEST(Signals, SweepStopsOnTermAndResumesToTheStraightSummary) {
  const std::string dir = test::TempDir("sweep-term");
  const std::string sweep = WriteTapeSweep(dir);
  const auto straight = test::RunCli("sweep '" + sweep + "' -j 2 -q --out '" + dir + "/straight'");
  ASSERT_EQ(straight.exit_code, 0) << straight.err;

  // SIGTERM to the sweep process alone (not its workers) once one task is complete.
  Background b = StartSweep(sweep, dir + "/stopped", "sweep-term-bg");
  const std::string runs = dir + "/stopped/tape/runs";
  WaitForCompleteRuns(b, runs, 1);
  ASSERT_EQ(kill(b.pid, SIGTERM), 0);
  Wait(&b);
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
  fs::remove_all(b.dir);
}

TEST(Signals, SweepStopsOnIntWithExit130AndNoWorkerGoesOn) {
  const std::string dir = test::TempDir("sweep-int");
  const std::string sweep = WriteTapeSweep(dir);
  Background b = StartSweep(sweep, dir + "/out", "sweep-int-bg");
  const std::string runs = dir + "/out/tape/runs";
  // Both workers running (their task folders exist), then SIGINT twice, 0.4 s apart (a repeat
  // within 0.25 s is the same request): whichever ends the sweep (the first at the workers'
  // tick boundary, the second at once, killing them), no worker goes on.
  for (int i = 0; i < 30000 && Entries(runs) < 2 && !fs::exists(b.dir + "/rc"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(kill(b.pid, SIGINT), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  kill(b.pid, SIGINT);  // the sweep may have ended already
  Wait(&b);
  EXPECT_EQ(b.exit_code, 130) << b.err;
  const size_t done = CompleteRuns(runs);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(CompleteRuns(runs), done) << "a worker went on after the sweep ended";
  EXPECT_FALSE(fs::exists(dir + "/out/tape/summary.csv"));
  fs::remove_all(dir);
  fs::remove_all(b.dir);
}

}  // namespace
}  // namespace fb
