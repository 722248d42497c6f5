// SIGINT and SIGTERM during a run: one line, exit 128 + signal, nothing that looks complete.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/test_support.h"

namespace fb {
namespace {

namespace fs = std::filesystem;

// A 50 s run on the tape takes seconds of wall time; the signal comes after one.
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

}  // namespace
}  // namespace fb
