// Several processes writing into one output folder at once (sweeps and CI do): each run's
// folder ends holding one complete result, never a failure, a temporary file or a mix.
#include <gtest/gtest.h>

#include <filesystem>
#include <future>
#include <nlohmann/json.hpp>
#include <vector>

#include "support/test_support.h"

namespace fb {
namespace {

namespace fs = std::filesystem;

const char* const kRun =
    "run scenarios/paper-sim/plane.json --only '*-hi' --set /task/duration_s=0.2 "
    "--set /task/tracking_start_s=0.1 -q";
const char* const kName = "sim-slider-plane-hi";

// Five processes of the same run into one --out, twenty times over.
TEST(SharedOutput, ConcurrentWritersOfOneRunNeverFailNorMix) {
  const std::string ref = test::TempDir("shared-ref");
  ASSERT_EQ(test::RunCli(std::string(kRun) + " --out '" + ref + "'").exit_code, 0);
  const std::string want = test::ReadFile(ref + "/" + kName + "/timeseries.csv");
  const std::string want_model = test::ReadFile(ref + "/" + kName + "/model.xml");
  ASSERT_FALSE(want.empty());
  for (int round = 0; round < 20; ++round) {
    const std::string out = test::TempDir("shared");
    std::vector<std::future<test::CliResult>> procs;
    for (int i = 0; i < 5; ++i)
      procs.push_back(std::async(std::launch::async, [&out] {
        return test::RunCli(std::string(kRun) + " --out '" + out + "'");
      }));
    for (auto& p : procs) {
      const test::CliResult r = p.get();
      EXPECT_EQ(r.exit_code, 0) << "round " << round << ": " << r.err;
    }
    const std::string dir = out + "/" + kName;
    EXPECT_EQ(test::ReadFile(dir + "/timeseries.csv"), want) << "round " << round;
    EXPECT_EQ(test::ReadFile(dir + "/model.xml"), want_model) << "round " << round;
    const auto m = nlohmann::json::parse(test::ReadFile(dir + "/metrics.json"));
    EXPECT_EQ(m["outcome"]["status"], "completed");
    for (const auto& e : fs::directory_iterator(dir))
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
          << "round " << round << ": " << e.path();
    fs::remove_all(out);
  }
  fs::remove_all(ref);
}

// Two different runs (a run list given twice is refused; different files with different names
// are not) writing into one --out side by side.
TEST(SharedOutput, DifferentRunsSideBySide) {
  const std::string out = test::TempDir("shared-two");
  auto a = std::async(std::launch::async,
                      [&out] { return test::RunCli(std::string(kRun) + " --out '" + out + "'"); });
  auto b = std::async(std::launch::async, [&out] {
    return test::RunCli(
        "run scenarios/paper-sim/sine.json --only '*-hi' --set /task/duration_s=0.2 --set "
        "/task/tracking_start_s=0.1 -q --out '" +
        out + "'");
  });
  EXPECT_EQ(a.get().exit_code, 0);
  EXPECT_EQ(b.get().exit_code, 0);
  EXPECT_TRUE(fs::is_regular_file(out + "/sim-slider-plane-hi/metrics.json"));
  EXPECT_TRUE(fs::is_regular_file(out + "/sim-slider-sine-hi/metrics.json"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace fb
