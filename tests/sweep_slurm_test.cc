// The Slurm backend against a real Slurm: scripts/slurm_local.sh brings up munged,
// slurmctld and slurmd on the local host; an 8-task sweep goes through sbatch as a job array
// with a dependent collect job, and its summary must be byte-identical to the local
// backend's. If Slurm cannot start, the test fails and prints the daemons' logs.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "support/test_support.h"

namespace fb {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const char* kSlurmDir = "/tmp/forcebench-slurm-test";

std::string Sh(const std::string& cmd) {
  const std::string out = test::TempDir("slurm-sh") + "/out";
  const int rc = std::system((cmd + " >'" + out + "' 2>&1").c_str());
  std::string text = test::ReadFile(out);
  if (rc != 0) text = "[exit " + std::to_string(rc) + "] " + text;
  return text;
}

class SweepSlurm : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("FB_SLURM_DIR", kSlurmDir, 1);
    setenv("SLURM_CONF", (std::string(kSlurmDir) + "/slurm.conf").c_str(), 1);
    start_log_ = Sh("bash '" + test::SourceDir() + "/scripts/slurm_local.sh' start");
  }
  static void TearDownTestSuite() {
    std::printf("%s\n", Sh("bash '" + test::SourceDir() + "/scripts/slurm_local.sh' stop").c_str());
  }
  static std::string start_log_;
};
std::string SweepSlurm::start_log_;

TEST_F(SweepSlurm, ArrayAndCollectJobGiveTheLocalSummary) {
  ASSERT_EQ(start_log_.rfind("[exit", 0), std::string::npos) << "Slurm did not start:\n"
                                                             << start_log_;
  const std::string dir = test::TempDir("sweep-slurm");
  const json j = {
      {"schema_version", 1},
      {"name", "slurm8"},
      {"base",
       {{{"file", test::SourceDir() + "/scenarios/paper-sim/plane.json"},
         {"only", {"*-ahi-0.05"}}}}},
      {"set", {{"/task/duration_s", 2}}},
      {"axes",
       json::array({{{"pointer", "/control/controller/sigma"},
                     {"range", {{"from", 0.01}, {"to", 0.1}, {"steps", 4}, {"scale", "log"}}}},
                    {{"name", "b_d"},
                     {"pointer", "/control/controller/b_d_N_s_per_m"},
                     {"values", {150, 250}}}})},
      {"metrics",
       {{{"name", "overshoot_pct"}, {"pointer", "/force_true/contact/overshoot_pct"}},
        {{"name", "rmse_N"}, {"pointer", "/force_true/tracking/rmse_N"}}}},
      {"objectives", {{{"metric", "overshoot_pct"}}, {{"metric", "rmse_N"}}}}};
  test::WriteFile(dir + "/slurm8.json", j.dump(2));
  const auto local =
      test::RunCli("sweep '" + dir + "/slurm8.json' -j 2 -q --out '" + dir + "/local'");
  ASSERT_EQ(local.exit_code, 0) << local.err;

  const auto sub = test::RunCli("sweep '" + dir +
                                "/slurm8.json' --backend slurm --slurm-limit 2 "
                                "--slurm-time 00:05:00 --slurm-mem 500M --out '" +
                                dir + "/slurm'");
  ASSERT_EQ(sub.exit_code, 0) << sub.err
                              << Sh("bash '" + test::SourceDir() + "/scripts/slurm_local.sh' logs");
  EXPECT_NE(sub.out.find("submitted array job"), std::string::npos) << sub.out;
  const std::string root = dir + "/slurm/slurm8";
  const std::string array = test::ReadFile(root + "/slurm/array.sh");
  EXPECT_NE(array.find("#SBATCH --array=0-7%2"), std::string::npos) << array;
  EXPECT_NE(array.find("#SBATCH --mem=500M"), std::string::npos) << array;

  // The collect job writes the summary once the array has ended (bounded wait).
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(root + "/summary.csv") &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(180))
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  ASSERT_TRUE(fs::exists(root + "/summary.csv"))
      << "no summary after 180 s\n"
      << Sh("squeue; sinfo") << Sh("cat '" + root + "'/slurm/logs/*")
      << Sh("bash '" + test::SourceDir() + "/scripts/slurm_local.sh' logs");
  // The collect job may still be writing summary.json; summary.csv is renamed in last.
  EXPECT_EQ(test::ReadFile(root + "/summary.csv"),
            test::ReadFile(dir + "/local/slurm8/summary.csv"));
  EXPECT_EQ(test::ReadFile(root + "/summary.json"),
            test::ReadFile(dir + "/local/slurm8/summary.json"));
  EXPECT_EQ(test::ReadFile(root + "/pareto.csv"), test::ReadFile(dir + "/local/slurm8/pareto.csv"));
  for (int i = 0; i < 8; ++i)
    EXPECT_TRUE(fs::exists(root + "/slurm/logs/task-" + std::to_string(i) + ".out")) << i;
  const std::string summary = test::ReadFile(root + "/summary.csv");
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 9);  // header + 8 tasks
  EXPECT_EQ(summary.find(",missing,"), std::string::npos) << summary;
}

}  // namespace
}  // namespace fb
