// Whole runs through the CLI: the result folder, determinism, divergence.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "runner/schema.h"
#include "scenario/json_strict.h"
#include "scenario/scenario.h"
#include "support/test_support.h"

namespace fb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* const kScenario = "scenarios/paper-sim/sine.json --only '*-dahi-exp'";

std::string RunInto(const std::string& out, const std::string& extra = "") {
  const auto r = test::RunCli(std::string("run ") + kScenario + " --out '" + out + "' " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out + "/sim-slider-sine-dahi-exp";
}

TEST(Run, WritesTheCompleteResultFolder) {
  const std::string dir = RunInto(test::TempDir("run"));
  for (const char* f :
       {"scenario.resolved.json", "model.xml", "metrics.json", "timeseries.csv", "run.log"})
    EXPECT_TRUE(fs::is_regular_file(dir + "/" + f)) << f;
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
        << "no temporary file is left behind: " << e.path();
  const std::string csv = test::ReadFile(dir + "/timeseries.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("t_s,f_true_N,f_meas_N,f_d_N,x_d_m,z_d_m,x_c_m,z_c_m,x_m,z_m,", 0), 0u)
      << header;
  EXPECT_NE(header.find("sigma,rho_m_per_s"), std::string::npos) << header;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1250);  // header + 5 s / 4 ms
  const json m = json::parse(test::ReadFile(dir + "/metrics.json"));
  EXPECT_EQ(m["outcome"]["status"], "completed");
  EXPECT_GT(m["force_true"]["contact"]["peak_force_N"].get<double>(), 30.0);
  EXPECT_EQ(m["schema_version"], 3);
  EXPECT_GT(m["timing"]["steps_per_second"].get<double>(), 0.0);
  EXPECT_GT(m["timing"]["real_time_factor"].get<double>(), 0.0);
  EXPECT_EQ(m["mujoco_warnings"]["count"], 0);
  EXPECT_EQ(m["context"]["physics_steps"], 1250 * 8);
  const std::string rev = m["context"]["git_revision"].get<std::string>();
  EXPECT_GE(rev.size(), 7u) << rev;
  EXPECT_EQ(m["context"]["mujoco_version"], 222);
  EXPECT_EQ(m["controller"]["sigma_bound"].get<double>(), 0.8 / 1.8);
  // The model as simulated carries the scenario's values.
  const std::string xml = test::ReadFile(dir + "/model.xml");
  EXPECT_NE(xml.find("frictionloss=\"3\""), std::string::npos);
}

// The resolved echo is itself a valid scenario that resolves to the same echo.
TEST(Run, ResolvedScenarioRoundTrips) {
  const std::string dir = RunInto(test::TempDir("resolved"));
  const std::string resolved = test::ReadFile(dir + "/scenario.resolved.json");
  const auto again = LoadScenarioJson(ParseStrictJson(resolved, "resolved"), "resolved");
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].resolved.dump(2) + "\n", resolved);
  const json j = json::parse(resolved);
  EXPECT_EQ(j["control"]["controller"]["alpha_per_N"], 0.2);  // from the preset
  EXPECT_EQ(j["sensor"]["delay_ticks"], 0);                   // a default
}

TEST(Run, SameScenarioSameSeedGivesIdenticalBytes) {
  const std::string a = RunInto(test::TempDir("det-a")), b = RunInto(test::TempDir("det-b"));
  for (const char* f : {"timeseries.csv", "scenario.resolved.json", "model.xml"})
    EXPECT_EQ(test::ReadFile(a + "/" + f), test::ReadFile(b + "/" + f)) << f;
  // metrics.json is equal as it is, but for its timing block.
  json ma = json::parse(test::ReadFile(a + "/metrics.json"));
  json mb = json::parse(test::ReadFile(b + "/metrics.json"));
  EXPECT_NE(ma["timing"], nullptr);
  ma.erase("timing");
  mb.erase("timing");
  EXPECT_EQ(ma, mb);
}

TEST(Run, DifferentSeedWithNoiseGivesDifferentSeries) {
  const std::string a = RunInto(test::TempDir("seed-a"));
  const std::string b = RunInto(test::TempDir("seed-b"), "--set /seed=2");
  EXPECT_NE(test::ReadFile(a + "/timeseries.csv"), test::ReadFile(b + "/timeseries.csv"));
  // Without noise the seed has nothing to change.
  const std::string c = RunInto(test::TempDir("seed-c"), "--set /sensor/noise_std_N=0");
  const std::string d =
      RunInto(test::TempDir("seed-d"), "--set /sensor/noise_std_N=0 --set /seed=2");
  EXPECT_EQ(test::ReadFile(c + "/timeseries.csv"), test::ReadFile(d + "/timeseries.csv"));
}

// A servo too stiff for the timestep (ω dt = π > 2 for the explicit PD) blows up: the run ends
// as "diverged" with exit code 1, and its metrics say so.
TEST(Run, DivergingRunEndsAsDivergedWithExitOne) {
  const std::string out = test::TempDir("diverge");
  const auto r = test::RunCli(std::string("run ") + kScenario + " --out '" + out +
                              "' --set /plant/servo_frequency_Hz=1000");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("run sim-slider-sine-dahi-exp diverged: "), std::string::npos) << r.err;
  const json m = json::parse(test::ReadFile(out + "/sim-slider-sine-dahi-exp/metrics.json"));
  EXPECT_EQ(m["outcome"]["status"], "diverged");
  EXPECT_LT(m["outcome"]["tick"].get<int>(), 1249);
  EXPECT_FALSE(m["outcome"]["reason"].get<std::string>().empty());
  EXPECT_NE(r.out.find("diverged"), std::string::npos) << "the summary shows it: " << r.out;
}

TEST(Run, VariantsShareTheBaseAndOverridesReachEveryVariant) {
  const auto r = test::RunCli("validate scenarios/paper-sim/plane.json --set /task/force_N=12");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 6) << r.out;  // 6 variants
  const auto p = test::RunCli(
      "validate scenarios/paper-sim/plane.json --only '*-ahi-0.05' --set /task/force_N=12 "
      "--print");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const json j = json::parse(p.out);
  EXPECT_EQ(j["name"], "sim-slider-plane-ahi-0.05");
  EXPECT_EQ(j["task"]["force_N"], 12);
  EXPECT_EQ(j["control"]["controller"]["sigma"], 0.05);
  EXPECT_EQ(j["workpiece"]["profile"], "plane");
}

TEST(Run, ListShowsScenariosControllersPresetsAndModels) {
  const auto r = test::RunCli("list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s :
       {"scenarios/paper-sim/plane.json", "dahi:", "sigma_max", "paper-exp", "slider.xml"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace fb
